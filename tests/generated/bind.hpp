// Every function of a generated header at double, by name, over dynamic sizes: the macro
// EOMGEN_BIND_HEADER(ns) defines ns::bound_functions<double>(p), at Params or a Prepared p (the
// default Params if none), with the sizes of each function's inputs, which each header's test hands
// to the checks (support/bound_functions.hpp). The checks take each function by name, and one
// that no check takes fails the test, so that a function added to the signatures is checked.
// The inputs reach the header as its fixed-size types, the results return as matrices (a
// scalar 1 x 1, a struct's members in order). A template, so that what the header does not
// define (if constexpr) is never instantiated.
//
// Written by eomgen::emit::binding_header() from the header's signatures
// (generator/ir/signature.cpp); the generator's tests compare it and EOMGEN_UPDATE_GOLDEN=1
// rewrites it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "support/bound_functions.hpp"

#define EOMGEN_BIND_HEADER(ns)                                                                                                \
  namespace ns {                                                                                                              \
  template <class S, class P = Params>                                                                                        \
  std::vector<eomgen::testing::BoundFunction> bound_functions([[maybe_unused]] const P& p = P{}) {                            \
    using eomgen::testing::as_mat;                                                                                            \
    using X = std::vector<Eigen::VectorXd>;                                                                                   \
    using R = std::vector<Eigen::MatrixXd>;                                                                                   \
    std::vector<eomgen::testing::BoundFunction> all;                                                                          \
    all.push_back({"mass_matrix", false, {"M"}, [p](int, const X& x) -> R {                                                   \
      const auto r = mass_matrix(Configuration<S>(x[0]), p);                                                                  \
      return {as_mat(r)};                                                                                                     \
    }, {nq}});                                                                                                                \
    all.push_back({"coriolis_vector", false, {"c"}, [p](int, const X& x) -> R {                                               \
      const auto r = coriolis_vector(Configuration<S>(x[0]), Vector<S>(x[1]), p);                                             \
      return {as_mat(r)};                                                                                                     \
    }, {nq, nv}});                                                                                                            \
    if constexpr (!floating_base)                                                                                             \
      all.push_back({"coriolis_matrix", false, {"C"}, [p](int, const X& x) -> R {                                             \
        const auto r = coriolis_matrix(Configuration<S>(x[0]), Vector<S>(x[1]), p);                                           \
        return {as_mat(r)};                                                                                                   \
      }, {nq, nv}});                                                                                                          \
    all.push_back({"gravity_vector", false, {"g"}, [p](int, const X& x) -> R {                                                \
      const auto r = gravity_vector(Configuration<S>(x[0]), p);                                                               \
      return {as_mat(r)};                                                                                                     \
    }, {nq}});                                                                                                                \
    all.push_back({"inverse_dynamics", false, {"tau"}, [p](int, const X& x) -> R {                                            \
      const auto r = inverse_dynamics(Configuration<S>(x[0]), Vector<S>(x[1]), Vector<S>(x[2]), p);                           \
      return {as_mat(r)};                                                                                                     \
    }, {nq, nv, nv}});                                                                                                        \
    if constexpr (has_forward_dynamics)                                                                                       \
      all.push_back({"forward_dynamics", false, {"qdd"}, [p](int, const X& x) -> R {                                          \
        const auto r = forward_dynamics(Configuration<S>(x[0]), Vector<S>(x[1]), Vector<S>(x[2]), p);                         \
        return {as_mat(r)};                                                                                                   \
      }, {nq, nv, nv}});                                                                                                      \
    all.push_back({"kinetic_energy", false, {"K"}, [p](int, const X& x) -> R {                                                \
      const auto r = kinetic_energy(Configuration<S>(x[0]), Vector<S>(x[1]), p);                                              \
      return {as_mat(r)};                                                                                                     \
    }, {nq, nv}});                                                                                                            \
    all.push_back({"potential_energy", false, {"P"}, [p](int, const X& x) -> R {                                              \
      const auto r = potential_energy(Configuration<S>(x[0]), p);                                                             \
      return {as_mat(r)};                                                                                                     \
    }, {nq}});                                                                                                                \
    all.push_back({"friction_torque", false, {"tau_f"}, [p](int, const X& x) -> R {                                           \
      const auto r = friction_torque(Vector<S>(x[0]), p);                                                                     \
      return {as_mat(r)};                                                                                                     \
    }, {nv}});                                                                                                                \
    all.push_back({"tip_wrench_torque", true, {"tau_tip"}, [p](int frame, const X& x) {                                       \
      return eomgen::testing::at_frame<num_frames>(frame, [&](auto k) -> R {                                                  \
        const auto r = tip_wrench_torque<decltype(k)::value>(Configuration<S>(x[0]), Wrench<S>(x[1]), p);                     \
        return {as_mat(r)};                                                                                                   \
      });                                                                                                                     \
    }, {nq, 6}});                                                                                                             \
    all.push_back({"nonlinear_effects", false, {"h"}, [p](int, const X& x) -> R {                                             \
      const auto r = nonlinear_effects(Configuration<S>(x[0]), Vector<S>(x[1]), p);                                           \
      return {as_mat(r)};                                                                                                     \
    }, {nq, nv}});                                                                                                            \
    all.push_back({"dynamics_terms", false, {"M", "h"}, [p](int, const X& x) -> R {                                           \
      const auto r = dynamics_terms(Configuration<S>(x[0]), Vector<S>(x[1]), p);                                              \
      return {as_mat(r.M), as_mat(r.h)};                                                                                      \
    }, {nq, nv}});                                                                                                            \
    all.push_back({"inverse_dynamics_derivatives", false, {"dtau_dq", "dtau_dqd"}, [p](int, const X& x) -> R {                \
      const auto r = inverse_dynamics_derivatives(Configuration<S>(x[0]), Vector<S>(x[1]), Vector<S>(x[2]), p);               \
      return {as_mat(r.dtau_dq), as_mat(r.dtau_dqd)};                                                                         \
    }, {nq, nv, nv}});                                                                                                        \
    if constexpr (has_forward_dynamics)                                                                                       \
      all.push_back({"forward_dynamics_derivatives", false, {"dqdd_dq", "dqdd_dqd", "dqdd_dtau"}, [p](int, const X& x) -> R { \
        const auto r = forward_dynamics_derivatives(Configuration<S>(x[0]), Vector<S>(x[1]), Vector<S>(x[2]), p);             \
        return {as_mat(r.dqdd_dq), as_mat(r.dqdd_dqd), as_mat(r.dqdd_dtau)};                                                  \
      }, {nq, nv, nv}});                                                                                                      \
    all.push_back({"center_of_mass", false, {"com"}, [p](int, const X& x) -> R {                                              \
      const auto r = center_of_mass(Configuration<S>(x[0]), p);                                                               \
      return {as_mat(r)};                                                                                                     \
    }, {nq}});                                                                                                                \
    all.push_back({"center_of_mass_jacobian", false, {"J_com"}, [p](int, const X& x) -> R {                                   \
      const auto r = center_of_mass_jacobian(Configuration<S>(x[0]), p);                                                      \
      return {as_mat(r)};                                                                                                     \
    }, {nq}});                                                                                                                \
    all.push_back({"centroidal_momentum_matrix", false, {"A_G"}, [p](int, const X& x) -> R {                                  \
      const auto r = centroidal_momentum_matrix(Configuration<S>(x[0]), p);                                                   \
      return {as_mat(r)};                                                                                                     \
    }, {nq}});                                                                                                                \
    all.push_back({"centroidal_momentum_bias", false, {"Adot_qd"}, [p](int, const X& x) -> R {                                \
      const auto r = centroidal_momentum_bias(Configuration<S>(x[0]), Vector<S>(x[1]), p);                                    \
      return {as_mat(r)};                                                                                                     \
    }, {nq, nv}});                                                                                                            \
    all.push_back({"tip_pose", true, {"T"}, [p](int frame, const X& x) {                                                      \
      return eomgen::testing::at_frame<num_frames>(frame, [&](auto k) -> R {                                                  \
        const auto r = tip_pose<decltype(k)::value>(Configuration<S>(x[0]), p);                                               \
        return {as_mat(r)};                                                                                                   \
      });                                                                                                                     \
    }, {nq}});                                                                                                                \
    all.push_back({"body_jacobian", true, {"J_b"}, [p](int frame, const X& x) {                                               \
      return eomgen::testing::at_frame<num_frames>(frame, [&](auto k) -> R {                                                  \
        const auto r = body_jacobian<decltype(k)::value>(Configuration<S>(x[0]), p);                                          \
        return {as_mat(r)};                                                                                                   \
      });                                                                                                                     \
    }, {nq}});                                                                                                                \
    all.push_back({"space_jacobian", true, {"J_s"}, [p](int frame, const X& x) {                                              \
      return eomgen::testing::at_frame<num_frames>(frame, [&](auto k) -> R {                                                  \
        const auto r = space_jacobian<decltype(k)::value>(Configuration<S>(x[0]), p);                                         \
        return {as_mat(r)};                                                                                                   \
      });                                                                                                                     \
    }, {nq}});                                                                                                                \
    all.push_back({"body_jacobian_dot_times_qd", true, {"Jdot_qd"}, [p](int frame, const X& x) {                              \
      return eomgen::testing::at_frame<num_frames>(frame, [&](auto k) -> R {                                                  \
        const auto r = body_jacobian_dot_times_qd<decltype(k)::value>(Configuration<S>(x[0]), Vector<S>(x[1]), p);            \
        return {as_mat(r)};                                                                                                   \
      });                                                                                                                     \
    }, {nq, nv}});                                                                                                            \
    all.push_back({"contact_jacobian", true, {"J_c"}, [p](int frame, const X& x) {                                            \
      return eomgen::testing::at_frame<num_frames>(frame, [&](auto k) -> R {                                                  \
        const auto r = contact_jacobian<decltype(k)::value>(Configuration<S>(x[0]), p);                                       \
        return {as_mat(r)};                                                                                                   \
      });                                                                                                                     \
    }, {nq}});                                                                                                                \
    all.push_back({"contact_jacobian_dot_times_qd", true, {"Jdot_qd"}, [p](int frame, const X& x) {                           \
      return eomgen::testing::at_frame<num_frames>(frame, [&](auto k) -> R {                                                  \
        const auto r = contact_jacobian_dot_times_qd<decltype(k)::value>(Configuration<S>(x[0]), Vector<S>(x[1]), p);         \
        return {as_mat(r)};                                                                                                   \
      });                                                                                                                     \
    }, {nq, nv}});                                                                                                            \
    return all;                                                                                                               \
  }                                                                                                                           \
  }

// The functions --regressor adds, the same way: ns::bound_regressor_functions<double>().
#define EOMGEN_BIND_REGRESSOR(ns)                                                                            \
  namespace ns {                                                                                             \
  template <class S, class P = Params>                                                                       \
  std::vector<eomgen::testing::BoundFunction> bound_regressor_functions([[maybe_unused]] const P& p = P{}) { \
    using eomgen::testing::as_mat;                                                                           \
    using X = std::vector<Eigen::VectorXd>;                                                                  \
    using R = std::vector<Eigen::MatrixXd>;                                                                  \
    std::vector<eomgen::testing::BoundFunction> all;                                                         \
    all.push_back({"regressor", false, {"Y"}, [](int, const X& x) -> R {                                     \
      const auto r = regressor(Configuration<S>(x[0]), Vector<S>(x[1]), Vector<S>(x[2]));                    \
      return {as_mat(r)};                                                                                    \
    }, {nq, nv, nv}});                                                                                       \
    all.push_back({"base_regressor", false, {"Y"}, [](int, const X& x) -> R {                                \
      const auto r = base_regressor(Configuration<S>(x[0]), Vector<S>(x[1]), Vector<S>(x[2]));               \
      return {as_mat(r)};                                                                                    \
    }, {nq, nv, nv}});                                                                                       \
    return all;                                                                                              \
  }                                                                                                          \
  }

// Every function's batch form (NAME_batch) against the function itself, state by state:
// ns::batch_errors<S>(q, v, F), and ns::regressor_batch_errors<S>(q, v, F) for --regressor's.
#define EOMGEN_BIND_BATCHES(ns)                                                                                                                                                                \
  namespace ns {                                                                                                                                                                               \
  template <class S>                                                                                                                                                                           \
  std::vector<std::pair<std::string, double>> batch_errors(const Eigen::Matrix<S, nq, Eigen::Dynamic>& q, [[maybe_unused]] const Eigen::Matrix<S, nv, Eigen::Dynamic>& v,                      \
      [[maybe_unused]] const Eigen::Matrix<S, 6, Eigen::Dynamic>& F) {                                                                                                                         \
    using eomgen::testing::flat;                                                                                                                                                               \
    const Eigen::Index n = q.cols();                                                                                                                                                           \
    std::vector<std::pair<std::string, double>> all;                                                                                                                                           \
    all.push_back({"mass_matrix", eomgen::testing::batch_error(mass_matrix_batch(q), [&](Eigen::Index j) {                                                                                     \
      const auto r = mass_matrix(Configuration<S>(q.col(j)));                                                                                                                                  \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    all.push_back({"coriolis_vector", eomgen::testing::batch_error(coriolis_vector_batch(q, v.middleCols(0 * n, n)), [&](Eigen::Index j) {                                                     \
      const auto r = coriolis_vector(Configuration<S>(q.col(j)), Vector<S>(v.middleCols(0 * n, n).col(j)));                                                                                    \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    if constexpr (!floating_base)                                                                                                                                                              \
      all.push_back({"coriolis_matrix", eomgen::testing::batch_error(coriolis_matrix_batch(q, v.middleCols(0 * n, n)), [&](Eigen::Index j) {                                                   \
        const auto r = coriolis_matrix(Configuration<S>(q.col(j)), Vector<S>(v.middleCols(0 * n, n).col(j)));                                                                                  \
        return flat<S>(r);                                                                                                                                                                     \
      })});                                                                                                                                                                                    \
    all.push_back({"gravity_vector", eomgen::testing::batch_error(gravity_vector_batch(q), [&](Eigen::Index j) {                                                                               \
      const auto r = gravity_vector(Configuration<S>(q.col(j)));                                                                                                                               \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    all.push_back({"inverse_dynamics", eomgen::testing::batch_error(inverse_dynamics_batch(q, v.middleCols(0 * n, n), v.middleCols(1 * n, n)), [&](Eigen::Index j) {                           \
      const auto r = inverse_dynamics(Configuration<S>(q.col(j)), Vector<S>(v.middleCols(0 * n, n).col(j)), Vector<S>(v.middleCols(1 * n, n).col(j)));                                         \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    if constexpr (has_forward_dynamics)                                                                                                                                                        \
      all.push_back({"forward_dynamics", eomgen::testing::batch_error(forward_dynamics_batch(q, v.middleCols(0 * n, n), v.middleCols(1 * n, n)), [&](Eigen::Index j) {                         \
        const auto r = forward_dynamics(Configuration<S>(q.col(j)), Vector<S>(v.middleCols(0 * n, n).col(j)), Vector<S>(v.middleCols(1 * n, n).col(j)));                                       \
        return flat<S>(r);                                                                                                                                                                     \
      })});                                                                                                                                                                                    \
    all.push_back({"kinetic_energy", eomgen::testing::batch_error(kinetic_energy_batch(q, v.middleCols(0 * n, n)), [&](Eigen::Index j) {                                                       \
      const auto r = kinetic_energy(Configuration<S>(q.col(j)), Vector<S>(v.middleCols(0 * n, n).col(j)));                                                                                     \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    all.push_back({"potential_energy", eomgen::testing::batch_error(potential_energy_batch(q), [&](Eigen::Index j) {                                                                           \
      const auto r = potential_energy(Configuration<S>(q.col(j)));                                                                                                                             \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    all.push_back({"friction_torque", eomgen::testing::batch_error(friction_torque_batch(v.middleCols(0 * n, n)), [&](Eigen::Index j) {                                                        \
      const auto r = friction_torque(Vector<S>(v.middleCols(0 * n, n).col(j)));                                                                                                                \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    all.push_back({"tip_wrench_torque", eomgen::testing::batch_error(tip_wrench_torque_batch<0>(q, F), [&](Eigen::Index j) {                                                                   \
      const auto r = tip_wrench_torque<0>(Configuration<S>(q.col(j)), Wrench<S>(F.col(j)));                                                                                                    \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    all.push_back({"nonlinear_effects", eomgen::testing::batch_error(nonlinear_effects_batch(q, v.middleCols(0 * n, n)), [&](Eigen::Index j) {                                                 \
      const auto r = nonlinear_effects(Configuration<S>(q.col(j)), Vector<S>(v.middleCols(0 * n, n).col(j)));                                                                                  \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    all.push_back({"dynamics_terms", eomgen::testing::batch_error(dynamics_terms_batch(q, v.middleCols(0 * n, n)), [&](Eigen::Index j) {                                                       \
      const auto r = dynamics_terms(Configuration<S>(q.col(j)), Vector<S>(v.middleCols(0 * n, n).col(j)));                                                                                     \
      return flat<S>(r.M, r.h);                                                                                                                                                                \
    })});                                                                                                                                                                                      \
    all.push_back({"inverse_dynamics_derivatives", eomgen::testing::batch_error(inverse_dynamics_derivatives_batch(q, v.middleCols(0 * n, n), v.middleCols(1 * n, n)), [&](Eigen::Index j) {   \
      const auto r = inverse_dynamics_derivatives(Configuration<S>(q.col(j)), Vector<S>(v.middleCols(0 * n, n).col(j)), Vector<S>(v.middleCols(1 * n, n).col(j)));                             \
      return flat<S>(r.dtau_dq, r.dtau_dqd);                                                                                                                                                   \
    })});                                                                                                                                                                                      \
    if constexpr (has_forward_dynamics)                                                                                                                                                        \
      all.push_back({"forward_dynamics_derivatives", eomgen::testing::batch_error(forward_dynamics_derivatives_batch(q, v.middleCols(0 * n, n), v.middleCols(1 * n, n)), [&](Eigen::Index j) { \
        const auto r = forward_dynamics_derivatives(Configuration<S>(q.col(j)), Vector<S>(v.middleCols(0 * n, n).col(j)), Vector<S>(v.middleCols(1 * n, n).col(j)));                           \
        return flat<S>(r.dqdd_dq, r.dqdd_dqd, r.dqdd_dtau);                                                                                                                                    \
      })});                                                                                                                                                                                    \
    all.push_back({"center_of_mass", eomgen::testing::batch_error(center_of_mass_batch(q), [&](Eigen::Index j) {                                                                               \
      const auto r = center_of_mass(Configuration<S>(q.col(j)));                                                                                                                               \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    all.push_back({"center_of_mass_jacobian", eomgen::testing::batch_error(center_of_mass_jacobian_batch(q), [&](Eigen::Index j) {                                                             \
      const auto r = center_of_mass_jacobian(Configuration<S>(q.col(j)));                                                                                                                      \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    all.push_back({"centroidal_momentum_matrix", eomgen::testing::batch_error(centroidal_momentum_matrix_batch(q), [&](Eigen::Index j) {                                                       \
      const auto r = centroidal_momentum_matrix(Configuration<S>(q.col(j)));                                                                                                                   \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    all.push_back({"centroidal_momentum_bias", eomgen::testing::batch_error(centroidal_momentum_bias_batch(q, v.middleCols(0 * n, n)), [&](Eigen::Index j) {                                   \
      const auto r = centroidal_momentum_bias(Configuration<S>(q.col(j)), Vector<S>(v.middleCols(0 * n, n).col(j)));                                                                           \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    all.push_back({"tip_pose", eomgen::testing::batch_error(tip_pose_batch<0>(q), [&](Eigen::Index j) {                                                                                        \
      const auto r = tip_pose<0>(Configuration<S>(q.col(j)));                                                                                                                                  \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    all.push_back({"body_jacobian", eomgen::testing::batch_error(body_jacobian_batch<0>(q), [&](Eigen::Index j) {                                                                              \
      const auto r = body_jacobian<0>(Configuration<S>(q.col(j)));                                                                                                                             \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    all.push_back({"space_jacobian", eomgen::testing::batch_error(space_jacobian_batch<0>(q), [&](Eigen::Index j) {                                                                            \
      const auto r = space_jacobian<0>(Configuration<S>(q.col(j)));                                                                                                                            \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    all.push_back({"body_jacobian_dot_times_qd", eomgen::testing::batch_error(body_jacobian_dot_times_qd_batch<0>(q, v.middleCols(0 * n, n)), [&](Eigen::Index j) {                            \
      const auto r = body_jacobian_dot_times_qd<0>(Configuration<S>(q.col(j)), Vector<S>(v.middleCols(0 * n, n).col(j)));                                                                      \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    all.push_back({"contact_jacobian", eomgen::testing::batch_error(contact_jacobian_batch<0>(q), [&](Eigen::Index j) {                                                                        \
      const auto r = contact_jacobian<0>(Configuration<S>(q.col(j)));                                                                                                                          \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    all.push_back({"contact_jacobian_dot_times_qd", eomgen::testing::batch_error(contact_jacobian_dot_times_qd_batch<0>(q, v.middleCols(0 * n, n)), [&](Eigen::Index j) {                      \
      const auto r = contact_jacobian_dot_times_qd<0>(Configuration<S>(q.col(j)), Vector<S>(v.middleCols(0 * n, n).col(j)));                                                                   \
      return flat<S>(r);                                                                                                                                                                       \
    })});                                                                                                                                                                                      \
    return all;                                                                                                                                                                                \
  }                                                                                                                                                                                            \
  }

#define EOMGEN_BIND_REGRESSOR_BATCHES(ns)                                                                                                                                           \
  namespace ns {                                                                                                                                                                    \
  template <class S>                                                                                                                                                                \
  std::vector<std::pair<std::string, double>> regressor_batch_errors(const Eigen::Matrix<S, nq, Eigen::Dynamic>& q, [[maybe_unused]] const Eigen::Matrix<S, nv, Eigen::Dynamic>& v, \
      [[maybe_unused]] const Eigen::Matrix<S, 6, Eigen::Dynamic>& F) {                                                                                                              \
    using eomgen::testing::flat;                                                                                                                                                    \
    const Eigen::Index n = q.cols();                                                                                                                                                \
    std::vector<std::pair<std::string, double>> all;                                                                                                                                \
    all.push_back({"regressor", eomgen::testing::batch_error(regressor_batch(q, v.middleCols(0 * n, n), v.middleCols(1 * n, n)), [&](Eigen::Index j) {                              \
      const auto r = regressor(Configuration<S>(q.col(j)), Vector<S>(v.middleCols(0 * n, n).col(j)), Vector<S>(v.middleCols(1 * n, n).col(j)));                                     \
      return flat<S>(r);                                                                                                                                                            \
    })});                                                                                                                                                                           \
    all.push_back({"base_regressor", eomgen::testing::batch_error(base_regressor_batch(q, v.middleCols(0 * n, n), v.middleCols(1 * n, n)), [&](Eigen::Index j) {                    \
      const auto r = base_regressor(Configuration<S>(q.col(j)), Vector<S>(v.middleCols(0 * n, n).col(j)), Vector<S>(v.middleCols(1 * n, n).col(j)));                                \
      return flat<S>(r);                                                                                                                                                            \
    })});                                                                                                                                                                           \
    return all;                                                                                                                                                                     \
  }                                                                                                                                                                                 \
  }
