// The numeric reference of eomgen: everything in one include.
#pragma once

#include "eomgen/aba.hpp"
#include "eomgen/centroidal.hpp"
#include "eomgen/closed_form.hpp"
#include "eomgen/contact.hpp"
#include "eomgen/coriolis.hpp"
#include "eomgen/crba.hpp"
#include "eomgen/frames.hpp"
#include "eomgen/kinematics.hpp"
#include "eomgen/model.hpp"
#include "eomgen/regressor.hpp"
#include "eomgen/rnea.hpp"
#include "eomgen/spatial.hpp"

// Build time, for a program that includes this header in many translation units: with
// EOMGEN_EXTERN_DOUBLE defined, the algorithms at S = double are only declared here (explicit
// instantiation declarations), and the one translation unit that also defines
// EOMGEN_INSTANTIATE_DOUBLE compiles them. eomgen's generator and tests do (runtime/double.cpp):
// each test file no longer instantiates RNEA, CRBA, ABA and the rest itself.
#if defined(EOMGEN_EXTERN_DOUBLE) || defined(EOMGEN_INSTANTIATE_DOUBLE)
// clang-format off
#define EOMGEN_DETAIL_DOUBLE(X)                                                                                          \
  X template const VectorX<double>& rnea(const Model<double>&, Data<double>&, const VecRef<double>&, const VecRef<double>&, \
                                         const VecRef<double>&, const WrenchArg<double>&, int);                           \
  X template const VectorX<double>& nonlinear_effects(const Model<double>&, Data<double>&, const VecRef<double>&,          \
                                                      const VecRef<double>&);                                             \
  X template const VectorX<double>& gravity_vector(const Model<double>&, Data<double>&, const VecRef<double>&);           \
  X template const VectorX<double>& coriolis_vector(const Model<double>&, Data<double>&, const VecRef<double>&,            \
                                                    const VecRef<double>&);                                               \
  X template const VectorX<double>& tip_wrench_torque(const Model<double>&, Data<double>&, const VecRef<double>&,          \
                                                      const WrenchArg<double>&, int);                                     \
  X template const MatrixX<double>& crba(const Model<double>&, Data<double>&, const VecRef<double>&);                     \
  X template const VectorX<double>& aba(const Model<double>&, Data<double>&, const VecRef<double>&, const VecRef<double>&,  \
                                        const VecRef<double>&, const WrenchArg<double>&, int);                            \
  X template const VectorX<double>& forward_dynamics(const Model<double>&, Data<double>&, const VecRef<double>&,           \
                                                     const VecRef<double>&, const VecRef<double>&,                        \
                                                     const WrenchArg<double>&, int);                                      \
  X template const VectorX<double>& forward_dynamics_ltl(const Model<double>&, Data<double>&, const VecRef<double>&,       \
                                                         const VecRef<double>&, const VecRef<double>&,                    \
                                                         const WrenchArg<double>&, int);                                  \
  X template const MatrixX<double>& coriolis_matrix(const Model<double>&, Data<double>&, const VecRef<double>&,            \
                                                    const VecRef<double>&);                                               \
  X template Transform<double> tip_pose(const Model<double>&, Data<double>&, const VecRef<double>&, int);                  \
  X template void body_jacobian(const Model<double>&, Data<double>&, const VecRef<double>&, Matrix6X<double>&, int);       \
  X template void space_jacobian(const Model<double>&, Data<double>&, const VecRef<double>&, Matrix6X<double>&, int);      \
  X template double kinetic_energy(const Model<double>&, Data<double>&, const VecRef<double>&, const VecRef<double>&);     \
  X template double potential_energy(const Model<double>&, Data<double>&, const VecRef<double>&);                         \
  X template Vec3<double> center_of_mass(const Model<double>&, Data<double>&, const VecRef<double>&);                     \
  X template void contact_jacobian(const Model<double>&, Data<double>&, const VecRef<double>&, Matrix3X<double>&, int);    \
  X template Vec3<double> contact_jacobian_dot_times_qd(const Model<double>&, Data<double>&, const VecRef<double>&,        \
                                                        const VecRef<double>&, int);                                      \
  X template double total_mass(const Model<double>&);                                                                     \
  X template void center_of_mass_jacobian(const Model<double>&, Data<double>&, const VecRef<double>&, Matrix3X<double>&); \
  X template void centroidal_momentum_matrix(const Model<double>&, Data<double>&, const VecRef<double>&,                  \
                                             Matrix6X<double>&);                                                          \
  X template Vec6<double> centroidal_momentum_bias(const Model<double>&, Data<double>&, const VecRef<double>&,            \
                                                   const VecRef<double>&);                                                \
  X template void contact_forward_dynamics(const Model<double>&, Data<double>&, const VecRef<double>&,                    \
                                           const VecRef<double>&, const VecRef<double>&, const ContactFrames&,            \
                                           VectorX<double>&, VectorX<double>&, const double&);                            \
  X template void impulse_dynamics(const Model<double>&, Data<double>&, const VecRef<double>&, const VecRef<double>&,      \
                                   const double&, const ContactFrames&, VectorX<double>&, VectorX<double>&);               \
  X template void operational_space_inertia_inverse(const Model<double>&, Data<double>&, const VecRef<double>&, int,      \
                                                    Mat6<double>&);                                                       \
  X template void operational_space_inertia(const Model<double>&, Data<double>&, const VecRef<double>&, int,              \
                                            Mat6<double>&);                                                               \
  X template const MatrixX<double>& regressor(const Model<double>&, Data<double>&, const VecRef<double>&,                  \
                                              const VecRef<double>&, const VecRef<double>&);                              \
  X template void update_transforms(const Model<double>&, Data<double>&, const VecRef<double>&);                          \
  X template void integrate(const Model<double>&, const VecRef<double>&, const VecRef<double>&, const double&,             \
                            VectorX<double>&);
// clang-format on
namespace eomgen {
#ifdef EOMGEN_INSTANTIATE_DOUBLE
EOMGEN_DETAIL_DOUBLE()
#else
EOMGEN_DETAIL_DOUBLE(extern)
#endif
}  // namespace eomgen
#undef EOMGEN_DETAIL_DOUBLE
#endif
