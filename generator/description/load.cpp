#include "description/load.hpp"

#include <stdexcept>

#include "description/format.hpp"
#include "description/input_file.hpp"
#include "description/mjcf.hpp"
#include "description/params.hpp"
#include "description/sdf.hpp"
#include "description/urdf.hpp"
#include "description/xacro.hpp"
#include "description/yaml_description.hpp"
#include "error.hpp"

namespace eomgen::description {

namespace {

model::Model read(const std::string& path, const LoadOptions& options) {
  const std::string text = read_description_file(path);
  const Format format = detect_format(path, text);
  if (options.model && format != Format::sdf)
    throw DescriptionError({path}, "--model", std::string("applies to SDF files only, found ") + format_name(format));
  switch (format) {
    case Format::urdf: return load_urdf(path, options);
    case Format::sdf: return load_sdf(path, options);
    case Format::yaml:
      if (options.tip) throw DescriptionError({path}, "--tip", "applies to URDF, xacro, SDF and MJCF files only");
      if (options.planar_base)
        throw DescriptionError({path}, "--planar-base",
                               "applies to URDF, xacro, SDF and MJCF files only; a YAML description states its joints itself");
      if (options.floating_base)
        throw DescriptionError({path}, "--floating-base",
                               "applies to URDF, xacro, SDF and MJCF files only; a YAML description states a floating base itself, with "
                               "`base: {type: floating, link: {...}}`");
      return load_yaml(path, options);
    case Format::xacro: return load_xacro(path, text, options);
    case Format::mjcf: return load_mjcf(path, options);
  }
  throw std::logic_error(std::string("load: no reader for ") + format_name(format));
}

}  // namespace

model::Model load(const std::string& path, const LoadOptions& options) {
  model::Model model = read(path, options);
  if (options.params) apply_params(model, *options.params);
  return model;
}

}  // namespace eomgen::description
