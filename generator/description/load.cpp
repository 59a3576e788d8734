#include "description/load.hpp"

#include "error.hpp"
#include "description/params.hpp"
#include "description/urdf.hpp"
#include "description/yaml_description.hpp"

namespace eomgen::description {

namespace {
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

model::Model read(const std::string& path, const LoadOptions& options) {
  if (ends_with(path, ".urdf") || ends_with(path, ".xml")) return load_urdf(path, options);
  if (ends_with(path, ".yaml") || ends_with(path, ".yml")) {
    if (options.tip) throw DescriptionError({path}, "--tip", "applies to URDF files only");
    if (options.floating_base)
      throw DescriptionError({path}, "--floating-base",
                             "applies to URDF files only; a YAML description states a floating base itself, with "
                             "`base: {type: floating, link: {...}}`");
    return load_yaml(path, options);
  }
  throw DescriptionError({path}, "", "unknown description format: expected a .yaml, .yml or .urdf file");
}
}  // namespace

model::Model load(const std::string& path, const LoadOptions& options) {
  model::Model model = read(path, options);
  if (options.params) apply_params(model, *options.params);
  return model;
}

}  // namespace eomgen::description
