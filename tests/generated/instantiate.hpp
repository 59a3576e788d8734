// Every function of a generated header instantiated with S = double and S = float, so that the
// compiler checks (and warns about) every body, and that the constants, written S(...), take
// no double into a float computation (-Wconversion). Frame 0 for the functions of a tip frame
// (the header tests call them at every frame).
#pragma once

#define EOMGEN_INSTANTIATE_HEADER(ns)                                                 \
  namespace ns {                                                                      \
  template <class S>                                                                  \
  S instantiate_every_function() {                                                    \
    const Configuration<S> q = Configuration<S>::Zero();                              \
    const Vector<S> v = Vector<S>::Zero();                                            \
    const Wrench<S> F = Wrench<S>::Zero();                                            \
    S sum = mass_matrix(q).sum() + coriolis_vector(q, v).sum() + gravity_vector(q).sum() + \
            inverse_dynamics(q, v, v).sum() + kinetic_energy(q, v) + potential_energy(q) + \
            friction_torque(v).sum() + tip_wrench_torque(q, F).sum() + nonlinear_effects(q, v).sum() + \
            dynamics_terms(q, v).h.sum() + inverse_dynamics_derivatives(q, v, v).dtau_dq.sum() + \
            tip_pose(q).sum() + body_jacobian(q).sum() + space_jacobian(q).sum() +     \
            body_jacobian_dot_times_qd(q, v).sum();                                   \
    if constexpr (!floating_base) sum += coriolis_matrix(q, v).sum();                 \
    if constexpr (has_forward_dynamics)                                               \
      sum += forward_dynamics(q, v, v).sum() + forward_dynamics_derivatives(q, v, v).dqdd_dtau.sum(); \
    return sum;                                                                       \
  }                                                                                   \
  template double instantiate_every_function<double>();                               \
  template float instantiate_every_function<float>();                                 \
  }
