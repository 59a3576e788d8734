// Explicit instantiation of every function of a generated header with S = double, so that the
// compiler checks (and warns about) every body (tip_wrench_torque at frame 0; the header tests
// call it at every frame).
#pragma once

#define EOMGEN_INSTANTIATE_HEADER(ns)                                                                          \
  namespace ns {                                                                                               \
  template Matrix<double> mass_matrix<double>(const Configuration<double>&, const Params&);                    \
  template Vector<double> coriolis_vector<double>(const Configuration<double>&, const Vector<double>&, const Params&); \
  template Matrix<double> coriolis_matrix<double>(const Configuration<double>&, const Vector<double>&, const Params&); \
  template Vector<double> gravity_vector<double>(const Configuration<double>&, const Params&);                 \
  template Vector<double> inverse_dynamics<double>(const Configuration<double>&, const Vector<double>&,        \
                                                   const Vector<double>&, const Params&);                      \
  template Vector<double> forward_dynamics<double>(const Configuration<double>&, const Vector<double>&,        \
                                                   const Vector<double>&, const Params&);                      \
  template double kinetic_energy<double>(const Configuration<double>&, const Vector<double>&, const Params&);  \
  template double potential_energy<double>(const Configuration<double>&, const Params&);                       \
  template Vector<double> friction_torque<double>(const Vector<double>&, const Params&);                       \
  template Vector<double> tip_wrench_torque<0, double>(const Configuration<double>&, const Wrench<double>&,    \
                                                       const Params&);                                         \
  }
