// MuJoCo's compiled model of an MJCF file, shared by the MJCF reader (description/mjcf.hpp) and
// the comparison with MuJoCo's own dynamics (description/mjcf_oracle.hpp). MuJoCo's compiler
// resolves what MJCF leaves implicit (defaults and childclass, includes, angles in degrees,
// inertias from geoms); this file hands it the description as its MuJoCo reads it.
//
// What does not enter rigid-body dynamics is dropped from the XML before MuJoCo sees it, so that
// a file written for a later MuJoCo loads with the one installed (2.2.2 refuses
// integrator="implicitfast", which most current Menagerie models set): <visual>, <statistic>,
// <keyframe>, <sensor>, <custom>, <extension>, <contact>, <size>, <tendon>, <deformable>;
// <option> but its gravity; materials, textures, height fields and skins; lights and cameras;
// geoms' and sites' contact and appearance attributes; actuators but their joint, gear,
// forcerange and forcelimited (actuators not on a joint altogether); equality constraints other
// than joint couplings; joint and body attributes of later MuJoCo versions that set actuator or
// passive forces. One warning lists what was dropped. The files are edited as tinyxml2 trees and
// handed to MuJoCo through its virtual file system, the included ones too; each element keeps
// its line, so MuJoCo's messages place it in the file.
//
// Mesh files that are missing (a model copied without its assets) are dropped with their geoms
// where no inertia depends on them: the body states its <inertial> (and the compiler does not
// set inertiafromgeom="true"), or the geom is fixed in the world. Otherwise the error names the
// mesh, the file looked for and the body whose inertia comes from it.
#pragma once

#include <mujoco/mujoco.h>

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "model/model.hpp"

namespace eomgen::description::mujoco {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;

/// MuJoCo's warnings and errors, while one lives, kept here: by default MuJoCo prints them,
/// writes MUJOCO_LOG.TXT in the working directory and ends the process on an error. An error
/// unwinds out of MuJoCo as a Stop (its compiler is C++; on x86-64 its C frames unwind too).
/// MuJoCo's handlers are global: one Handlers at a time.
class Handlers {
 public:
  struct Stop : std::runtime_error {
    using std::runtime_error::runtime_error;
  };
  Handlers();
  ~Handlers();
  Handlers(const Handlers&) = delete;
  Handlers& operator=(const Handlers&) = delete;
  /// The warnings since the newest Handlers was made.
  static std::vector<std::string>& messages();

 private:
  static void warn(const char* message);
  [[noreturn]] static void stop(const char* message);
  void (*warning_)(const char*);
  void (*error_)(const char*);
};

/// "MuJoCo 2.2.2": the version the model is compiled by.
std::string version();

struct Compiled {
  ModelPtr model;
  /// What was dropped before compiling (one line), and mesh files missing (one line).
  std::vector<std::string> warnings;
  /// Tendons and equality constraints the model does not have (names, or the element's kind),
  /// for the reader's one warning about them, placed at the first.
  std::vector<std::string> unmodelled;
  model::Location unmodelled_at;
  /// Where each named body, joint and site is: {"body" | "joint" | "site" | "equality", name}.
  std::map<std::pair<std::string, std::string>, model::Location> places;
  model::Location root;  // the <mujoco> element of the file
};

/// The file at `path` (and the files it includes) compiled by MuJoCo. Throws a DescriptionError
/// for what the XML pass refuses (description/xml.hpp), for missing files, and with MuJoCo's
/// own message, placed at the line it names, when MuJoCo cannot compile it.
Compiled compile(const std::string& path);

/// The names eomgen gives MuJoCo's bodies and joints: their own, or, for one MJCF leaves
/// unnamed, "body<id>" or "joint<id>" (made unique against the others). body 0 is "world".
std::vector<std::string> body_names(const mjModel& m);
std::vector<std::string> joint_names(const mjModel& m);

}  // namespace eomgen::description::mujoco
