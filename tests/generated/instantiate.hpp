// Every function of a generated header instantiated with S = double and S = float, so that the
// compiler checks (and warns about) every body, and that the constants, written S(...), take
// no double into a float computation (-Wconversion). Frame 0 for the functions of a tip frame
// (the header tests call them at every frame).
//
// Written by eomgen::emit::instantiation_header() from the header's signatures
// (generator/ir/signature.cpp); the generator's tests compare it and EOMGEN_UPDATE_GOLDEN=1
// rewrites it.
#pragma once

#define EOMGEN_INSTANTIATE_HEADER(ns)                                                                              \
  namespace ns {                                                                                                   \
  template <class S>                                                                                               \
  S instantiate_every_function() {                                                                                 \
    [[maybe_unused]] const Configuration<S> q = Configuration<S>::Zero();                                          \
    [[maybe_unused]] const Vector<S> v = Vector<S>::Zero();                                                        \
    [[maybe_unused]] const Wrench<S> F = Wrench<S>::Zero();                                                        \
    S sum = S(0);                                                                                                  \
    sum += mass_matrix(q).sum();                                                                                   \
    sum += coriolis_vector(q, v).sum();                                                                            \
    if constexpr (!floating_base) sum += coriolis_matrix(q, v).sum();                                              \
    sum += gravity_vector(q).sum();                                                                                \
    sum += inverse_dynamics(q, v, v).sum();                                                                        \
    if constexpr (has_forward_dynamics) sum += forward_dynamics(q, v, v).sum();                                    \
    sum += kinetic_energy(q, v);                                                                                   \
    sum += potential_energy(q);                                                                                    \
    sum += friction_torque(v).sum();                                                                               \
    sum += tip_wrench_torque(q, F).sum();                                                                          \
    sum += nonlinear_effects(q, v).sum();                                                                          \
    sum += dynamics_terms(q, v).M.sum();                                                                           \
    sum += inverse_dynamics_derivatives(q, v, v).dtau_dq.sum();                                                    \
    if constexpr (has_forward_dynamics) sum += forward_dynamics_derivatives(q, v, v).dqdd_dq.sum();                \
    sum += center_of_mass(q).sum();                                                                                \
    sum += center_of_mass_jacobian(q).sum();                                                                       \
    sum += centroidal_momentum_matrix(q).sum();                                                                    \
    sum += centroidal_momentum_bias(q, v).sum();                                                                   \
    sum += tip_pose(q).sum();                                                                                      \
    sum += body_jacobian(q).sum();                                                                                 \
    sum += space_jacobian(q).sum();                                                                                \
    sum += body_jacobian_dot_times_qd(q, v).sum();                                                                 \
    sum += contact_jacobian(q).sum();                                                                              \
    sum += contact_jacobian_dot_times_qd(q, v).sum();                                                              \
    sum += total_mass<ParamsOf<S>>();                                                                              \
    if constexpr (has_contact_dynamics) {                                                                          \
      sum += contact_forward_dynamics<0, 0>(q, v, v).lambda.sum() + contact_forward_dynamics<>(q, v, v).qdd.sum(); \
      sum += impulse_dynamics<0, 0>(q, v, S(0)).impulse.sum();                                                     \
      sum += operational_space_inertia_inverse(q).sum() + operational_space_inertia(q).sum();                      \
    }                                                                                                              \
    return sum;                                                                                                    \
  }                                                                                                                \
  template double instantiate_every_function<double>();                                                            \
  template float instantiate_every_function<float>();                                                              \
  }
