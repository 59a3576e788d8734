#include "model/to_runtime.hpp"

#include "eomgen/frames.hpp"

namespace eomgen::model {

namespace {
Transform<double> evaluate_pose(const Pose& pose, const GiNaC::exmap& values) {
  return {evaluate_mat3(pose.R, values), evaluate_vec3(pose.p, values)};
}

/// A link's bodies as one (its payload merged): their spatial inertias summed about the frame's
/// origin, then stated about the total centre of mass.
void combine_bodies(const Joint& j, const GiNaC::exmap& values, JointFrame<double>& f) {
  SpatialInertia<double> sum;
  for (const Body& b : j.bodies())
    sum += SpatialInertia<double>::from_com(evaluate(b.mass, values), evaluate_vec3(b.com, values), evaluate_mat3(b.inertia, values));
  f.mass = sum.m;
  f.com = sum.m != 0 ? sum.com() : evaluate_vec3(j.link.com, values);
  const Eigen::Matrix3d C = eomgen::skew<double>(f.com);
  f.inertia = sum.I + sum.m * C * C;  // I_c = I_o + m [c]^T [c]
}
}  // namespace

eomgen::Model<double> to_runtime(const Model& model) { return to_runtime(model, model.defaults()); }

eomgen::Model<double> to_runtime(const Model& model, const GiNaC::exmap& values) {
  std::vector<JointFrame<double>> frames;
  std::vector<int> parent;
  for (const Joint& j : model.joints) {
    JointFrame<double> f;
    f.name = j.name.raw();
    f.origin = evaluate_pose(j.origin, values);
    for (unsigned k = 0; k < 6; ++k) f.screw[k] = evaluate(j.screw(k, 0), values);
    f.mass = evaluate(j.link.mass, values);
    f.com = evaluate_vec3(j.link.com, values);
    f.inertia = evaluate_mat3(j.link.inertia, values);
    if (!j.attached.empty()) combine_bodies(j, values, f);
    f.armature = evaluate(j.armature, values);
    frames.push_back(f);
    parent.push_back(j.parent);
  }
  std::vector<TipFrame<double>> tips;
  for (const Frame& t : model.tips) tips.push_back({t.name.empty() ? std::string("tip") : t.name.raw(), t.link, evaluate_pose(t.pose, values)});
  auto runtime = make_tree_from_frames<double>(frames, std::move(parent), tips, evaluate_vec3(model.gravity, values));
  if (model.floating_base) {
    const double m = evaluate(model.base.mass, values);
    const Eigen::Vector3d c = evaluate_vec3(model.base.com, values);
    runtime = with_floating_base(std::move(runtime),
                                 SpatialInertia<double>::from_com(m, c, evaluate_mat3(model.base.inertia, values)));
  }
  if (model.coupled()) {
    // A coupled joint's coordinate in the runtime is its source's, as in the Model.
    std::vector<int> coordinate;
    std::vector<double> multiplier, offset;
    for (int i = 0; i < model.dof(); ++i) {
      coordinate.push_back(model.coordinate(i));
      multiplier.push_back(evaluate(model.multiplier(i), values));
      offset.push_back(evaluate(model.offset(i), values));
    }
    runtime = with_coupling(std::move(runtime), std::move(coordinate), std::move(multiplier), std::move(offset));
  }
  runtime.name = model.name;
  return runtime;
}

}  // namespace eomgen::model
