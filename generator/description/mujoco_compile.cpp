#include "description/mujoco_compile.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "description/checks.hpp"
#include "description/input_file.hpp"
#include "description/xml.hpp"
#include "error.hpp"

namespace eomgen::description::mujoco {

namespace {

using tinyxml2::XMLElement;
namespace fs = std::filesystem;

/// The most files one model may include (MuJoCo refuses an include cycle; this bounds a chain).
constexpr std::size_t max_files = 200;

struct Source {
  std::string path;
  std::unique_ptr<XmlDocument> xml;
};

bool named(const XMLElement* e, const char* name) { return std::strcmp(e->Name(), name) == 0; }

bool is_one_of(const char* name, std::initializer_list<const char*> names) {
  return std::any_of(names.begin(), names.end(), [&](const char* n) { return std::strcmp(name, n) == 0; });
}

/// Every element below `root`, in document order, without recursion; collected first, so that
/// the caller may delete what it visits (a deleted element's descendants are skipped).
std::vector<XMLElement*> descendants(XMLElement* root) {
  std::vector<XMLElement*> out;
  std::vector<XMLElement*> stack;
  for (XMLElement* c = root->LastChildElement(); c; c = c->PreviousSiblingElement()) stack.push_back(c);
  while (!stack.empty()) {
    XMLElement* e = stack.back();
    stack.pop_back();
    out.push_back(e);
    for (XMLElement* c = e->LastChildElement(); c; c = c->PreviousSiblingElement()) stack.push_back(c);
  }
  return out;
}

bool inside(const XMLElement* e, const char* ancestor) {
  for (const tinyxml2::XMLNode* p = e->Parent(); p && p->ToElement(); p = p->Parent())
    if (named(p->ToElement(), ancestor)) return true;
  return false;
}

/// What was dropped, each once, in the order first met.
class Notes {
 public:
  void add(const std::string& what) {
    if (seen_.insert(what).second) order_.push_back(what);
  }
  bool empty() const { return order_.empty(); }
  std::string listed() const {
    std::string out;
    for (const std::string& s : order_) out += (out.empty() ? "" : ", ") + s;
    return out;
  }

 private:
  std::set<std::string> seen_;
  std::vector<std::string> order_;
};

/// Removes the attributes named (those present), noting each as "<element> <attribute>".
void drop_attributes(XMLElement* e, std::initializer_list<const char*> attributes, Notes& notes, const std::string& label) {
  for (const char* a : attributes)
    if (e->Attribute(a)) {
      e->DeleteAttribute(a);
      notes.add(label.empty() ? std::string(e->Name()) + " " + a : label);
    }
}

/// Keeps only the attributes named; the others are noted under `label`.
void keep_attributes(XMLElement* e, std::initializer_list<const char*> kept, Notes& notes, const std::string& label) {
  std::vector<std::string> gone;
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next())
    if (!is_one_of(a->Name(), kept)) gone.push_back(a->Name());
  for (const std::string& a : gone) {
    e->DeleteAttribute(a.c_str());
    notes.add(label.empty() ? std::string(e->Name()) + " " + a : label);
  }
}

/// Deletes elements from a tree while a walk of descendants() goes on: what is gone (an element
/// and everything below it) is skipped.
class Eraser {
 public:
  void erase(XMLElement* e) {
    gone_.insert(e);
    for (const XMLElement* d : descendants(e)) gone_.insert(d);
    e->Parent()->DeleteChild(e);
  }
  bool gone(const XMLElement* e) const { return gone_.count(e) > 0; }

 private:
  std::set<const XMLElement*> gone_;
};

const std::initializer_list<const char*> actuator_kinds = {"general",  "motor",    "position", "velocity",
                                                           "intvelocity", "damper", "cylinder", "muscle",
                                                           "adhesion", "dcmotor", "plugin"};
const std::initializer_list<const char*> actuator_kept = {"name", "class", "joint", "gear", "forcerange", "forcelimited"};
const std::initializer_list<const char*> geom_dropped = {"material", "rgba",  "contype", "conaffinity", "condim",
                                                         "group",    "priority", "friction", "solmix",   "solref",
                                                         "solimp",   "margin", "gap",     "fluidshape", "fluidcoef",
                                                         "user"};

/// The edits of one file: see the top of mujoco_compile.hpp.
void drop_what_is_not_dynamics(XmlDocument& xml, Notes& notes, std::vector<std::string>& unmodelled,
                               std::vector<model::Location>& unmodelled_at) {
  Eraser eraser;
  const auto remove = [&](XMLElement* e, Notes& n, const std::string& label) {
    n.add(label);
    eraser.erase(e);
  };
  for (XMLElement* e : descendants(xml.tree().RootElement())) {
    if (eraser.gone(e)) continue;
    const char* name = e->Name();
    tinyxml2::XMLNode* parent_node = e->Parent();
    XMLElement* parent = parent_node ? parent_node->ToElement() : nullptr;
    if (parent == nullptr) continue;
    if (named(parent, "mujoco")) {
      if (is_one_of(name, {"visual", "statistic", "keyframe", "sensor", "custom", "extension", "contact", "size",
                           "deformable"})) {
        remove(e, notes, "<" + std::string(name) + ">");
        continue;
      }
      if (named(e, "tendon")) {
        for (const XMLElement* t = e->FirstChildElement(); t; t = t->NextSiblingElement()) {
          unmodelled.push_back(std::string("tendon ") + (t->Attribute("name") ? t->Attribute("name") : t->Name()));
          unmodelled_at.push_back(xml.at(t));
        }
        eraser.erase(e);
        continue;
      }
      if (named(e, "option")) {
        keep_attributes(e, {"gravity"}, notes, "");
        while (XMLElement* c = e->FirstChildElement()) remove(c, notes, "<option><" + std::string(c->Name()) + ">");
        continue;
      }
      if (named(e, "compiler")) {
        drop_attributes(e, {"texturedir", "usethread", "convexhull"}, notes, "");
        while (XMLElement* c = e->FirstChildElement()) remove(c, notes, "<compiler><" + std::string(c->Name()) + ">");
        continue;
      }
    }
    if (named(parent, "asset") && is_one_of(name, {"texture", "material", "skin", "hfield"})) {
      remove(e, notes, "materials, textures, height fields and skins");
      continue;
    }
    if (named(parent, "default")) {
      if (is_one_of(name, {"material", "tendon", "pair", "camera", "light"})) {
        remove(e, notes, "defaults of " + std::string(name) + "s");
        continue;
      }
      if (is_one_of(name, actuator_kinds)) {
        // One actuator default per class in MuJoCo: the kinds' attributes merged into <general>.
        XMLElement* general = parent->FirstChildElement("general");
        if (general == nullptr || general == e) {
          e->SetName("general");
          keep_attributes(e, {"gear", "forcerange", "forcelimited"}, notes, "actuator attributes but gear and forcerange");
          continue;
        }
        for (const char* a : {"gear", "forcerange", "forcelimited"})
          if (const char* v = e->Attribute(a)) general->SetAttribute(a, v);
        remove(e, notes, "actuator attributes but gear and forcerange");
        continue;
      }
    }
    if (named(parent, "actuator")) {
      if (e->Attribute("joint") == nullptr) {
        remove(e, notes, "actuators not on a joint");
        continue;
      }
      e->SetName("general");
      keep_attributes(e, actuator_kept, notes, "actuator attributes but gear and forcerange");
      continue;
    }
    if (named(parent, "equality")) {
      if (!named(e, "joint")) {
        unmodelled.push_back(std::string("equality ") + e->Name() + (e->Attribute("name") ? std::string(" ") + e->Attribute("name") : ""));
        unmodelled_at.push_back(xml.at(e));
        eraser.erase(e);
        continue;
      }
      keep_attributes(e, {"name", "class", "joint1", "joint2", "polycoef", "active"}, notes,
                      "equality solver attributes");
      continue;
    }
    if ((named(parent, "body") || named(parent, "worldbody") || named(parent, "frame")) &&
        is_one_of(name, {"light", "camera"})) {
      remove(e, notes, "lights and cameras");
      continue;
    }
    if (named(e, "geom")) {
      drop_attributes(e, geom_dropped, notes, "geoms' contact and appearance attributes");
      if (e->Attribute("hfield")) remove(e, notes, "materials, textures, height fields and skins");
      continue;
    }
    if (named(e, "site")) drop_attributes(e, {"material", "rgba", "group", "user"}, notes, "sites' appearance");
    if (named(e, "joint") && !named(parent, "equality") && !named(parent, "fixed"))
      drop_attributes(e, {"actuatorfrcrange", "actuatorfrclimited", "actuatorgravcomp", "group", "user"}, notes, "");
    if (named(e, "body")) drop_attributes(e, {"gravcomp", "user"}, notes, "");
  }
}

/// The <compiler> attribute `a` of the model (the first that sets it), or null.
const char* compiler_setting(const std::vector<Source>& sources, const char* a) {
  for (const Source& s : sources)
    for (const XMLElement* e : descendants(s.xml->tree().RootElement()))
      if (named(e, "compiler") && e->Attribute(a)) return e->Attribute(a);
  return nullptr;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// Mesh files that are missing: their geoms and assets dropped where no inertia comes from them.
void drop_missing_meshes(const std::string& path, std::vector<Source>& sources, std::vector<std::string>& warnings) {
  const fs::path model_dir = fs::path(path).parent_path();
  const char* meshdir = compiler_setting(sources, "meshdir");
  if (meshdir == nullptr) meshdir = compiler_setting(sources, "assetdir");
  const char* from_geoms = compiler_setting(sources, "inertiafromgeom");
  const std::string inertia_from_geoms = from_geoms ? lower(from_geoms) : "auto";
  struct Missing {
    std::string file, looked_at;
    XMLElement* asset;
    model::Location where;
  };
  std::map<std::string, Missing> missing;
  std::vector<std::string> order;
  for (Source& s : sources)
    for (XMLElement* e : descendants(s.xml->tree().RootElement())) {
      if (!named(e, "mesh") || !inside(e, "asset") || e->Attribute("file") == nullptr) continue;
      const std::string file = e->Attribute("file");
      fs::path at = file;
      if (at.is_relative()) at = model_dir / (meshdir ? fs::path(meshdir) : fs::path()) / at;
      std::error_code ec;
      if (fs::is_regular_file(at, ec)) continue;
      const std::string name = e->Attribute("name") ? e->Attribute("name") : fs::path(file).stem().string();
      if (!missing.count(name)) order.push_back(name);
      missing[name] = {file, at.lexically_normal().string(), e, s.xml->at(e)};
    }
  if (missing.empty()) return;

  Problems problems;
  std::size_t dropped = 0;
  Eraser eraser;
  for (Source& s : sources)
    for (XMLElement* e : descendants(s.xml->tree().RootElement())) {
      if (eraser.gone(e) || !named(e, "geom") || e->Attribute("mesh") == nullptr || !missing.count(e->Attribute("mesh"))) continue;
      if (!inside(e, "worldbody")) continue;  // a default's geom
      const Missing& m = missing.at(e->Attribute("mesh"));
      const XMLElement* body = e;
      do body = body->Parent()->ToElement();
      while (body && !named(body, "body") && !named(body, "worldbody"));
      const bool static_geom = body == nullptr || named(body, "worldbody");
      const bool stated = body && body->FirstChildElement("inertial") != nullptr;
      if (static_geom || inertia_from_geoms == "false" || (stated && inertia_from_geoms != "true")) {
        eraser.erase(e);
        ++dropped;
        continue;
      }
      const std::string body_name = body->Attribute("name") ? body->Attribute("name") : "(unnamed)";
      problems.add(s.xml->at(e), "geom[mesh=" + std::string(e->Attribute("mesh")) + "]",
                   "the mesh file " + quote(m.file) + " is missing (looked for at " + quote(m.looked_at) +
                       "), and body '" + body_name + "' takes its inertia from its geoms, this one among them (" +
                       (inertia_from_geoms == "true" ? "compiler inertiafromgeom=\"true\""
                                                     : "the body has no <inertial>") +
                       "): give the model its mesh files (a checkout of its folder), or the body an <inertial>");
    }
  problems.raise();
  for (auto& [name, m] : missing) m.asset->Parent()->DeleteChild(m.asset);
  const Missing& first = missing.at(order.front());
  warnings.push_back(warning_line(first.where, "asset.mesh",
                                  std::to_string(missing.size()) + " mesh files are missing (the first, " + quote(first.file) +
                                      ", looked for at " + quote(first.looked_at) + "): " + std::to_string(dropped) +
                                      " geoms of them dropped, which do not enter the dynamics (their bodies state "
                                      "their <inertial>)"));
}

/// The number after `key` in `text` ("line 12", "line = 12"), or 0.
int number_after(const std::string& text, const std::string& key) {
  const std::size_t at = text.find(key);
  if (at == std::string::npos) return 0;
  std::size_t i = at + key.size();
  int n = 0;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])) && n < 100000000) n = n * 10 + (text[i++] - '0');
  return n;
}

/// The quoted word after `key` ("Element 'option'"), or "".
std::string quoted_after(const std::string& text, const std::string& key) {
  const std::size_t at = text.find(key);
  if (at == std::string::npos) return "";
  const std::size_t end = text.find('\'', at + key.size());
  return end == std::string::npos ? "" : text.substr(at + key.size(), end - at - key.size());
}

/// MuJoCo's message as a DescriptionError at the line it names, in the file that has an element
/// there (the file itself, or one it includes).
[[noreturn]] void compile_error(const std::string& path, const std::vector<Source>& sources, const std::string& error) {
  std::string message = error.substr(0, error.find('\n'));
  for (const char* prefix : {"XML Error: ", "Error: "})
    if (message.rfind(prefix, 0) == 0) message.erase(0, std::strlen(prefix));
  const std::string element = quoted_after(error, "Element '");
  const std::string object = [&] {
    const std::size_t at = error.find("Object name = ");
    if (at == std::string::npos) return std::string();
    const std::size_t end = error.find(',', at);
    return error.substr(at + 14, end == std::string::npos ? std::string::npos : end - at - 14);
  }();
  const int line = std::max(number_after(error, "line = "), number_after(error, ", line "));
  model::Location where{path};
  if (line > 0) {
    where.line = line;
    bool found = false;
    for (const Source& s : sources) {
      for (const XMLElement* e : descendants(s.xml->tree().RootElement())) {
        if (e->GetLineNum() != line) continue;
        if (!element.empty() && element != e->Name()) continue;
        if (!object.empty() && (e->Attribute("name") == nullptr || object != e->Attribute("name"))) continue;
        where = s.xml->at(e);
        found = true;
        break;
      }
      if (found) break;
    }
  }
  // MuJoCo numbers an included file's elements 0: the one element of that name with the
  // attribute the message names, if one alone has it.
  const std::string attribute = quoted_after(error, "attribute '");
  if (line == 0 && !element.empty() && !attribute.empty()) {
    std::vector<model::Location> candidates;
    for (const Source& s : sources)
      for (const XMLElement* e : descendants(s.xml->tree().RootElement()))
        if (element == e->Name() && e->Attribute(attribute.c_str())) candidates.push_back(s.xml->at(e));
    if (candidates.size() == 1) where = candidates.front();
  }
  if (!element.empty()) message = "<" + element + ">: " + message;
  if (error.find("unrecognized") != std::string::npos || error.find("invalid keyword") != std::string::npos)
    message += " (" + version() + ", which eomgen compiles with, does not read it, and it is not among what " +
               "eomgen drops as outside rigid-body dynamics: a later MuJoCo's element or attribute, which may change "
               "the model)";
  throw DescriptionError(where, "", version() + " cannot compile it: " + one_line(message));
}

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

}  // namespace

std::string version() { return std::string("MuJoCo ") + mj_versionString(); }

Handlers::Handlers() : warning_(mju_user_warning), error_(mju_user_error) {
  messages().clear();
  mju_user_warning = &warn;
  mju_user_error = &stop;
}

Handlers::~Handlers() {
  mju_user_warning = warning_;
  mju_user_error = error_;
}

std::vector<std::string>& Handlers::messages() {
  static std::vector<std::string> kept;
  return kept;
}

void Handlers::warn(const char* message) { messages().push_back(message ? message : ""); }

void Handlers::stop(const char* message) { throw Stop(message ? message : ""); }

Compiled compile(const std::string& path) {
  Compiled out;
  std::vector<Source> sources;
  const std::string text = read_description_file(path);
  sources.push_back({path, std::make_unique<XmlDocument>(path, text)});
  const XMLElement* top = sources.front().xml->root();
  if (top == nullptr || !named(top, "mujoco"))
    throw DescriptionError({path}, "", "expected a <mujoco> element at the top of an MJCF file");
  out.root = sources.front().xml->at(top);

  // The included files, read as MuJoCo reads them: paths relative to the model's folder.
  const fs::path model_dir = fs::path(path).parent_path();
  std::set<std::string> read{fs::path(path).lexically_normal().string()};
  for (std::size_t k = 0; k < sources.size(); ++k) {
    for (const XMLElement* e : descendants(sources[k].xml->tree().RootElement())) {
      if (!named(e, "include")) continue;
      const char* file = e->Attribute("file");
      if (file == nullptr) throw DescriptionError(sources[k].xml->at(e), "include.file", "expected a file to include, found none");
      fs::path at = file;
      if (at.is_relative()) at = model_dir / at;
      const std::string key = at.lexically_normal().string();
      if (!read.insert(key).second)
        throw DescriptionError(sources[k].xml->at(e), "include.file", "expected each file included once, found " + quote(file) + " again");
      if (sources.size() >= max_files)
        throw DescriptionError(sources[k].xml->at(e), "include", "expected at most " + std::to_string(max_files) + " files");
      std::string included;
      try {
        included = read_description_file(key);
      } catch (const DescriptionError& unreadable) {  // placed at the <include> that names the file
        throw DescriptionError(sources[k].xml->at(e), "include.file", unreadable.what());
      }
      auto xml = std::make_unique<XmlDocument>(key, included);
      if (xml->root() == nullptr || !named(xml->root(), "mujoco"))
        throw DescriptionError({key}, "", "expected a <mujoco> element at the top of an included MJCF file");
      sources.push_back({key, std::move(xml)});
    }
  }

  // Where the named elements are, before anything is edited.
  for (const Source& s : sources)
    for (const XMLElement* e : descendants(s.xml->tree().RootElement())) {
      const char* name = e->Attribute("name");
      if (name == nullptr) continue;
      const char* kind = named(e, "freejoint") ? "joint" : e->Name();
      if (named(e->Parent()->ToElement(), "equality")) kind = "equality";
      else if (!is_one_of(kind, {"body", "joint", "site"}) || !inside(e, "worldbody")) continue;
      out.places.emplace(std::pair<std::string, std::string>(kind, name), s.xml->at(e));
    }

  Notes notes;
  std::vector<model::Location> unmodelled_at;
  for (Source& s : sources) drop_what_is_not_dynamics(*s.xml, notes, out.unmodelled, unmodelled_at);
  if (!unmodelled_at.empty()) out.unmodelled_at = unmodelled_at.front();
  drop_missing_meshes(path, sources, out.warnings);
  // Later MuJoCo versions take a range as a limit by default (compiler autolimits="true"), and
  // files written for them leave `limited` out; 2.2.2 refuses a range without it.
  if (compiler_setting(sources, "autolimits") == nullptr) {
    tinyxml2::XMLDocument& tree = sources.front().xml->tree();
    XMLElement* compiler = tree.RootElement()->FirstChildElement("compiler");
    if (compiler == nullptr) compiler = tree.RootElement()->InsertNewChildElement("compiler");
    compiler->SetAttribute("autolimits", "true");
    out.warnings.push_back(warning_line(out.root, "compiler.autolimits",
                                        "not set: \"true\", later MuJoCo versions' default (a range is a limit), "
                                        "with which " + version() + " reads files that leave `limited` out"));
  }
  if (!notes.empty())
    out.warnings.insert(out.warnings.begin(),
                        warning_line(out.root, "",
                                     "dropped before " + version() + " compiles the model, as outside rigid-body "
                                     "dynamics: " + notes.listed()));

  // MuJoCo's virtual file system keeps a file's name without its folder.
  const std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  for (const Source& s : sources) {
    const std::string edited = s.xml->text(true);
    const std::string name = fs::path(s.path).filename().string();
    if (name.size() >= mjMAXVFSNAME) throw DescriptionError({s.path}, "", "expected a file name of fewer than " + std::to_string(mjMAXVFSNAME) + " bytes");
    const int status = mj_makeEmptyFileVFS(vfs.get(), s.path.c_str(), static_cast<int>(edited.size()));
    if (status == 2)
      throw DescriptionError({s.path}, "include.file",
                             "expected included files of distinct names, found a second " + quote(name) +
                                 " (MuJoCo finds an included file by its name alone)");
    if (status != 0) throw DescriptionError({s.path}, "include", "too many files for MuJoCo's virtual file system");
    const int id = mj_findFileVFS(vfs.get(), s.path.c_str());
    std::memcpy(vfs->filedata[id], edited.data(), edited.size());
  }
  char error[2000] = "";
  {
    const Handlers handlers;
    try {
      out.model.reset(mj_loadXML(path.c_str(), vfs.get(), error, sizeof error));
    } catch (const Handlers::Stop& e) {
      throw DescriptionError({path}, "", version() + " stopped: " + one_line(e.what()));
    }
    for (const std::string& m : Handlers::messages())
      out.warnings.push_back(warning_line(out.root, "", version() + ": " + one_line(m)));
  }
  if (!out.model) compile_error(path, sources, error[0] ? error : "MuJoCo gave no reason");
  return out;
}

namespace {

std::vector<std::string> names_of(const mjModel& m, int count, int type, const char* made) {
  std::vector<std::string> names(static_cast<std::size_t>(count));
  std::set<std::string> taken;
  for (int k = 0; k < count; ++k)
    if (const char* n = mj_id2name(&m, type, k); n && *n) names[static_cast<std::size_t>(k)] = n, taken.insert(n);
  for (int k = 0; k < count; ++k) {
    std::string& n = names[static_cast<std::size_t>(k)];
    if (!n.empty()) continue;
    n = made + std::to_string(k);
    while (taken.count(n)) n += "_";
    taken.insert(n);
  }
  return names;
}

}  // namespace

std::vector<std::string> body_names(const mjModel& m) {
  std::vector<std::string> names = names_of(m, m.nbody, mjOBJ_BODY, "body");
  return names;
}

std::vector<std::string> joint_names(const mjModel& m) { return names_of(m, m.njnt, mjOBJ_JOINT, "joint"); }

}  // namespace eomgen::description::mujoco
