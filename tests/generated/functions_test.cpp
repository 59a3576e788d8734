// eomgen generate --functions: the UR5's header with three functions only (tests/CMakeLists.txt:
// ur5_functions, generated at build time), compiled with eomgen's warnings, against the runtime
// on 1,000 random states (100 under the sanitizers) (generate_test.cpp checks that the others are not in it).
#include <doctest/doctest.h>

#include <random>
#include <string>

#include "description/load.hpp"
#include "eomgen/runtime.hpp"
#include "model/to_runtime.hpp"
#include "support/checks.hpp"
#include "support/proof_states.hpp"
#include "ur5_functions.hpp"

namespace {

namespace robot = ur5_functions;

}  // namespace

TEST_CASE("generate --functions: the UR5's mass_matrix, inverse_dynamics and tip_pose alone equal the runtime on 1,000 random states (100 under the sanitizers)") {
  static_assert(!robot::has_forward_dynamics, "forward_dynamics was not asked for");
  const eomgen::Model<double> rt =
      eomgen::model::to_runtime(eomgen::description::load(std::string(EOMGEN_SOURCE_DIR) + "/robots/ur5.yaml"));
  eomgen::Data<double> data(rt);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3, 3);
  double worst[3] = {0, 0, 0};
  for (int k = 0; k < eomgen::testing::proof_states; ++k) {
    robot::Vector<double> q, qd, qdd;
    for (int i = 0; i < robot::nv; ++i) q[i] = u(rng), qd[i] = u(rng), qdd[i] = u(rng);
    const Eigen::VectorXd qx = q, qdx = qd, qddx = qdd;
    worst[0] = std::max(worst[0], eomgen::testing::rel_error(robot::mass_matrix(q), eomgen::crba(rt, data, qx)));
    worst[1] = std::max(worst[1], eomgen::testing::rel_error(robot::inverse_dynamics(q, qd, qdd), eomgen::rnea(rt, data, qx, qdx, qddx)));
    worst[2] = std::max(worst[2], eomgen::testing::rel_error(robot::tip_pose<0>(q), eomgen::tip_pose(rt, data, qx, 0).matrix()));
  }
  CHECK(worst[0] < 1e-10);
  CHECK(worst[1] < 1e-10);
  CHECK(worst[2] < 1e-10);
}
