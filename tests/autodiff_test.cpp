// The runtime is templated on the scalar: instantiated with Eigen's forward-mode AutoDiffScalar,
// its derivatives must match central differences of the double version. The derivative vector
// has a fixed size (7, the most coordinates used here): with dynamic-size derivatives, Eigen's
// AutoDiffScalar cannot mix constants and variables inside one nested scalar expression.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "support/autodiff_model.hpp"
#include "support/checks.hpp"
#include "support/robots.hpp"

using namespace eomgen;
using namespace eomgen::testing;
constexpr int max_dof = 7;
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, max_dof, 1>>;

TEST_CASE("d tau / d q and d M / d q by autodiff equal central differences") {
  for (const auto& model : {ur5(), random_chain(7, 5), two_arm(), free_body()}) {
    CAPTURE(model.name);
    const int n = model.nv(), nq = model.nq();
    const Model<AD> model_ad = cast_model<AD>(model);
    Data<AD> data_ad(model_ad);
    Data<double> data(model);
    std::mt19937 rng(9);
    const VectorX<double> q = random_configuration(rng, model, M_PI), qd = random_state(rng, n, 2),
                          qdd = random_state(rng, n, 5);
    VectorX<AD> q_ad(nq);
    REQUIRE(nq <= max_dof);
    for (int j = 0; j < nq; ++j) q_ad[j] = AD(q[j], max_dof, j);
    const VectorX<AD> tau_ad = rnea(model_ad, data_ad, q_ad, qd.cast<AD>(), qdd.cast<AD>());
    const MatrixX<AD> M_ad = crba(model_ad, data_ad, q_ad);
    const VectorX<AD> qdd_ad = aba(model_ad, data_ad, q_ad, qd.cast<AD>(), qdd.cast<AD>());
    const double h = 1e-6;
    for (int j = 0; j < nq; ++j) {
      CAPTURE(j);
      const VectorX<double> qp = q + h * VectorX<double>::Unit(nq, j), qm = q - h * VectorX<double>::Unit(nq, j);
      // Each call returns a reference into data: copy the first result before the second call.
      const VectorX<double> tau_p = rnea(model, data, qp, qd, qdd), tau_m = rnea(model, data, qm, qd, qdd);
      const MatrixX<double> M_p = crba(model, data, qp), M_m = crba(model, data, qm);
      const VectorX<double> qdd_p = aba(model, data, qp, qd, qdd), qdd_m = aba(model, data, qm, qd, qdd);
      const VectorX<double> dtau = (tau_p - tau_m) / (2 * h), dqdd = (qdd_p - qdd_m) / (2 * h);
      const MatrixX<double> dM = (M_p - M_m) / (2 * h);
      VectorX<double> dtau_ad(n), dqdd_ad(n);
      MatrixX<double> dM_ad(n, n);
      for (int r = 0; r < n; ++r) {
        dtau_ad[r] = tau_ad[r].derivatives()[j];
        dqdd_ad[r] = qdd_ad[r].derivatives()[j];
        for (int c = 0; c < n; ++c) dM_ad(r, c) = M_ad(r, c).derivatives()[j];
      }
      CHECK_CLOSE(dtau_ad, dtau, 1e-6);
      CHECK_CLOSE(dM_ad, dM, 1e-6);
      CHECK_CLOSE(dqdd_ad, dqdd, 1e-6);
    }
  }
}
