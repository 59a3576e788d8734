#include "symbolic/schedules.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "symbolic/newton_euler.hpp"
#include "symbolic/solve.hpp"

namespace eomgen::symbolic {

using GiNaC::ex;
using GiNaC::matrix;

Quantity scalar(std::string name, const ex& e) { return Quantity(std::move(name), matrix(1, 1, GiNaC::lst{e})); }

namespace {

/// Adds output `output`'s entries (r, k) as lane lanes[k] of row of[r], where that lane is within
/// the row (the others are zero); `lower`: only k <= r, a symmetric output's (mirrored as written).
void add_lane_entries(TangentRows& rows, std::size_t output, const std::vector<int>& of, const std::vector<unsigned>& lanes,
                      bool lower = false) {
  for (unsigned r = 0; r < of.size(); ++r) {
    if (of[r] < 0) continue;
    const unsigned width = rows.rows[static_cast<std::size_t>(of[r])].width;
    for (unsigned k = 0; k < (lower ? r + 1 : lanes.size()); ++k)
      if (lanes[k] < width) rows.entries.push_back({output, r, k, of[r], lanes[k]});
  }
}

/// "joint joint2 (link2 has no mass)", "joints j5, j6 (wrist_3, tool have no mass)", or, where the
/// links have mass, "joint j3 (the links it moves have no inertia about its axis)".
model::Text singular_text(const model::Model& model, const std::vector<int>& joints) {
  model::Text massless;
  int n_massless = 0;
  model::Text names = joints.size() > 1 ? "joints " : "joint ";
  for (std::size_t k = 0; k < joints.size(); ++k) names += (k ? ", " : "") + model.joints[joints[k]].name;
  for (const int j : model.subtree(joints.front()))
    if (const auto bodies = model.joints[j].bodies();
        std::all_of(bodies.begin(), bodies.end(), [&](const model::Body& b) { return model::evaluate(b.mass, model.defaults()) == 0; }))
      massless += (n_massless++ ? ", " : "") + model.joints[j].link_name;
  if (n_massless == 0)
    return names + fmt::format(" (the links {} moves have no inertia about {} axis)", joints.size() > 1 ? "they" : "it",
                               joints.size() > 1 ? "their" : "its");
  return names + " (" + massless + (n_massless > 1 ? " have" : " has") + " no mass)";
}

}  // namespace

std::vector<FunctionSchedules> function_schedules(const model::Model& model, StructuredEquations& eq,
                                                  std::vector<GiNaC::symbol>& tau_in, const ScheduleOptions& request) {
  const std::optional<std::set<std::string>>& selection = request.selection;
  const auto wanted = [&](std::initializer_list<const char*> names) {
    return !selection || std::any_of(names.begin(), names.end(), [&](const char* name) { return selection->count(name) > 0; });
  };
  const auto n = static_cast<unsigned>(model.nv());
  const unsigned ov = n - static_cast<unsigned>(model.coordinates());                   // a floating base's velocity entries
  const unsigned oq = static_cast<unsigned>(model.nq()) - static_cast<unsigned>(model.coordinates());  // and configuration entries
  Dag& dag = eq.dag;
  const bool friction = model.has_friction();
  matrix tau(n, 1), tau_ne(n, 1), h(n, 1), h_ne(n, 1), b(n, 1);
  tau_in.clear();
  for (unsigned k = 0; k < n; ++k) {
    tau_in.emplace_back("tau_in" + std::to_string(k + 1));
    const ex f = friction ? eq.friction(k, 0) : ex(0);
    tau(k, 0) = dag.node(eq.tau(k, 0) + f);
    tau_ne(k, 0) = dag.node(eq.tau_newton_euler(k, 0) + f);
    h(k, 0) = dag.node(eq.c(k, 0) + eq.g(k, 0) + f);
    h_ne(k, 0) = dag.node(eq.h_newton_euler(k, 0) + f);
  }
  // Two schedules of the same equations (Lagrange's on the DAG, and Newton-Euler): each function
  // takes the one with fewer operations.
  std::vector<FunctionSchedules> out;
  const auto add = [&](const std::string& name, std::vector<Schedule> candidates) {
    if (wanted({name.c_str()})) out.push_back({name, std::move(candidates)});
  };
  const std::string lagrange = "Lagrange's equations", newton_euler = "Newton-Euler";
  // A floating base: Newton-Euler alone (see StructuredEquations).
  const auto schedules = [&](Schedule by_lagrange, Schedule by_newton_euler) {
    if (model.floating_base) return std::vector<Schedule>{std::move(by_newton_euler)};
    return std::vector<Schedule>{std::move(by_lagrange), std::move(by_newton_euler)};
  };
  // M twice: the Hessian of K in qd (Lagrange's), and d tau/d qdd of Newton-Euler's tau, which
  // shares the transforms with Newton-Euler's h (dynamics_terms, forward dynamics).
  matrix M_ne(n, n);
  for (unsigned r = 0; r < n; ++r)
    for (unsigned k = r; k < n; ++k) M_ne(r, k) = M_ne(k, r) = dag.diff(eq.tau_newton_euler(r, 0), eq.qdd[k]);
  // x = M^-1 rhs by the straight-line factorization (a tree's without fill-in); nothing when a
  // pivot folds to zero, which depends on M alone.
  const auto solve = [&](const matrix& M, const matrix& rhs) {
    return model.is_chain() ? solve_ldlt(dag, M, rhs) : solve_tree(dag, M, rhs);
  };
  const matrix& M_crb = eq.M_composite;
  const std::string composite = "composite rigid bodies", crb_ne = "M: " + composite + ", c + g: " + newton_euler;
  const auto solved_by = [&](const matrix& M, const matrix& bias, const std::string& schedule) {
    for (unsigned k = 0; k < n; ++k) b(k, 0) = dag.node(tau_in[k] - bias(k, 0));
    std::optional<matrix> qdd = solve(M, b);
    return qdd ? std::optional<Schedule>(Schedule{Quantity("qdd", *qdd), schedule}) : std::nullopt;
  };
  const auto solved = [&](const matrix& bias, const std::string& schedule) {
    return solved_by(schedule == newton_euler ? M_ne : eq.M, bias, "M, c + g: " + schedule);
  };
  // Tangent programs are tried without elimination and with a few slacks (Dag::TangentOptions).
  const std::vector<Dag::TangentOptions> tangent_options = {{false, 0, 1}, {true, 0, 1}, {true, 10, 1}, {true, 20, 1}};
  // M (and h) as rows, for the C++ header of a fixed base: Newton-Euler's tau = M qdd + h as rows
  // of lanes qdd_1, ..., qdd_n, column k of M in qdd_k's lane; with h, lanes (1, qdd_1, ...,
  // qdd_n), h in lane 0 (TangentOptions::affine). The velocities and the bias terms stay scalars;
  // the accelerations and forces, linear in qdd, are rows, h riding along in lane 0. Each tau_k's
  // row keeps only the lanes up to qdd_k's: h_k and M(r, k) for r <= k, the rest being M's
  // symmetry.
  const auto by_rows = [&](bool with_h) {
    std::vector<Schedule> candidates;
    if (!request.tangent_rows || model.floating_base) return candidates;
    // Friction is added to h's entries, not carried in lane 0: tau's rows are then the moments'
    // own rows, not copies of them with a lane added.
    std::vector<ex> ys;
    matrix friction_of(n, 1);
    for (unsigned k = 0; k < n; ++k) {
      ys.push_back(eq.tau_newton_euler(k, 0));
      if (friction) friction_of(k, 0) = eq.friction(k, 0);
    }
    for (Dag::TangentOptions options : tangent_options) {
      options.group = 4, options.affine = with_h;
      Dag::TangentProgram program = dag.tangent_program(ys, eq.qdd, options);
      std::vector<unsigned> lanes;
      for (unsigned k = 0; k < n; ++k) lanes.push_back(program.lane[k] + 1);
      program.narrow(lanes, options.group);
      TangentRows rows{program.rows, {}};
      if (with_h) add_lane_entries(rows, 1, program.outputs, {0});
      add_lane_entries(rows, 0, program.outputs, program.lane, true);
      std::vector<Quantity> outputs{Quantity("M", matrix(n, n), true)};
      if (with_h) outputs.push_back(Quantity("h", friction_of));
      const std::string schedule = (with_h ? "M, h: " : "M: ") + newton_euler + (with_h ? " as rows of (1, qdd)" : " as rows of qdd");
      candidates.emplace_back(std::move(outputs), std::move(rows), options.eliminate ? schedule : schedule + ", forward mode");
    }
    return candidates;
  };
  std::vector<Schedule> masses = {{Quantity("M", eq.M, true), lagrange},
                                   {Quantity("M", M_ne, true), newton_euler},
                                   {Quantity("M", M_crb, true), composite}};
  if (wanted({"mass_matrix"}))
    for (Schedule& c : by_rows(false)) masses.push_back(std::move(c));
  add("mass_matrix", std::move(masses));
  add("coriolis_vector", schedules({Quantity("c", eq.c), lagrange}, {Quantity("c", eq.c_newton_euler), newton_euler}));
  if (eq.has_coriolis_matrix && wanted({"coriolis_matrix"})) {
    // C twice: the Christoffel sum as 1/2 d c/d qd (Lagrange's c), and, the same matrix, from
    // C + C^T = Mdot and C - C^T = N - N^T with N = d (M qd)/d q: C = (Mdot + N - N^T) / 2, Mdot
    // one time derivative of the composite-rigid-body M and M qd Newton-Euler's tau at qd = 0,
    // qdd = qd less g (the momentum, O(n)), so O(n^2) operations for both (the UR5's 2084
    // against 3590 for the first, chain12's 12322 against 20869).
    GiNaC::exmap momentum_at;
    for (unsigned k = 0; k < n; ++k) momentum_at[eq.qd[k]] = 0, momentum_at[eq.qdd[k]] = eq.qd[k];
    std::vector<ex> tau_at;
    for (unsigned k = 0; k < n; ++k) tau_at.push_back(eq.tau_newton_euler(k, 0));
    const std::vector<ex> tau_momentum = dag.substitute(tau_at, momentum_at);
    std::vector<ex> momentum(n);
    for (unsigned k = 0; k < n; ++k) momentum[k] = dag.node(tau_momentum[k] - eq.g_newton_euler(k, 0));
    matrix N(n, n), C(n, n);
    for (unsigned r = 0; r < n; ++r)
      for (unsigned k = 0; k < n; ++k) N(r, k) = dag.diff(momentum[r], eq.q[k]);
    for (unsigned r = 0; r < n; ++r)
      for (unsigned k = 0; k < n; ++k)
        C(r, k) = dag.node((dag.time_derivative(M_crb(r, k)) + N(r, k) - N(k, r)) / 2);
    std::vector<Schedule> coriolis = {{Quantity("C", eq.C), "1/2 d c/d qd"},
                                       {Quantity("C", C), "(Mdot + N - N^T)/2, N = d (M qd)/d q"}};
    if (request.tangent_rows && !model.floating_base) {
      // And 1/2 d c/d qd of Newton-Euler's c as rows of lanes qd_1, ..., qd_n (as the derivatives).
      std::vector<ex> half;
      for (unsigned k = 0; k < n; ++k) half.push_back(dag.node(eq.c_newton_euler(k, 0) / 2));
      for (Dag::TangentOptions options : tangent_options) {
        options.group = 4;
        const Dag::TangentProgram program = dag.tangent_program(half, eq.qd, options);
        TangentRows rows{program.rows, {}};
        add_lane_entries(rows, 0, program.outputs, program.lane);
        coriolis.emplace_back(std::vector<Quantity>{Quantity("C", matrix(n, n))}, std::move(rows),
                              "1/2 d c/d qd of Newton-Euler's c, as rows" + std::string(options.eliminate ? "" : ", forward mode"));
      }
    }
    add("coriolis_matrix", std::move(coriolis));
  }
  add("gravity_vector", schedules({Quantity("g", eq.g), lagrange}, {Quantity("g", eq.g_newton_euler), newton_euler}));
  add("inverse_dynamics", schedules({Quantity("tau", tau), lagrange}, {Quantity("tau", tau_ne), newton_euler}));
  if (request.forward_dynamics && wanted({"forward_dynamics"})) {
    std::optional<Schedule> by_newton_euler = solved(h_ne, newton_euler);
    std::optional<Schedule> by_lagrange = model.floating_base ? by_newton_euler : solved(h, lagrange);
    std::optional<Schedule> by_composite = solved_by(M_crb, h_ne, crb_ne);
    if (by_lagrange && by_newton_euler && by_composite) {
      std::vector<Schedule> candidates = schedules(std::move(*by_lagrange), std::move(*by_newton_euler));
      candidates.push_back(std::move(*by_composite));
      add("forward_dynamics", std::move(candidates));
    }
  }
  add("kinetic_energy", {{scalar("K", eq.K), ""}});
  add("potential_energy", {{scalar("P", eq.P), ""}});
  add("friction_torque", {{Quantity("tau_f", eq.friction), ""}});
  for (const matrix& tip : eq.tip) add("tip_wrench_torque", {{Quantity("tau_tip", tip), ""}});

  // h = c + g (+ friction) alone, and with M from one routine (the kinematics shared).
  add("nonlinear_effects", schedules({Quantity("h", h), lagrange}, {Quantity("h", h_ne), newton_euler}));
  std::vector<Schedule> terms = {{{Quantity("M", eq.M, true), Quantity("h", h)}, lagrange},
                                  {{Quantity("M", eq.M, true), Quantity("h", h_ne)}, "M: " + lagrange + ", h: " + newton_euler},
                                  {{Quantity("M", M_ne, true), Quantity("h", h_ne)}, newton_euler},
                                  {{Quantity("M", M_crb, true), Quantity("h", h_ne)}, "M: " + composite + ", h: " + newton_euler}};
  if (wanted({"dynamics_terms"}))
    for (Schedule& c : by_rows(true)) terms.push_back(std::move(c));
  add("dynamics_terms", std::move(terms));
  const bool derivatives = wanted({"inverse_dynamics_derivatives", "forward_dynamics_derivatives"});

  // The derivatives of tau (without friction's sign term, whose derivative is zero where it is
  // defined) on the DAG: d tau/d q_k, d tau/d qd_k. A floating base's columns are in its tangent
  // space, (dtheta, dp) in {b} as its twist: tau depends on its pose only through gravity in {b},
  // g_b = R_0b^T g, whose rate for a rotation dtheta is g_b x dtheta, and enters tau as -g_b next
  // to the base's linear acceleration, so d tau/d theta = -dtau/dvd_b [g_b]_x.
  //
  // The joints' columns are the tangents of Dag::tangent_program (forward mode after vertex
  // elimination), tried with a few slacks and without elimination, the one with the fewest
  // operations kept. For the C++ header of a fixed base (`tangent_rows`) they stay rows of lanes,
  // computed four lanes at a time; otherwise the rows are expanded lane by lane into nodes.
  //
  // The viscous friction is differentiated with the rest: tau + viscous qd (its sign term left
  // out).
  const auto with_viscous = [&](const matrix& t) {
    std::vector<ex> ys;
    for (unsigned r = 0; r < n; ++r) ys.push_back(t(r, 0));
    for (int j = 0; j < model.dof(); ++j) {
      // A coupled joint's viscous torque a viscous (a qd) in its coordinate's row.
      const auto u = static_cast<unsigned>(model.coordinate(j)) + ov;
      const ex a = model.multiplier(j);
      ys[u] = dag.node(ys[u] + a * a * model.joints[static_cast<unsigned>(j)].viscous * eq.qd[u]);
    }
    return ys;
  };
  const std::vector<ex> ys_ne = with_viscous(eq.tau_newton_euler);
  std::vector<GiNaC::symbol> xs;
  for (unsigned k = 0; k < n; ++k) xs.push_back(eq.qd[k]);
  for (unsigned k = ov; k < n; ++k) xs.push_back(eq.q[k - ov + oq]);
  const auto tau_derivatives = [&](const matrix& t) {
    const std::vector<ex> ys = with_viscous(t);
    std::optional<std::pair<matrix, matrix>> best;
    int best_ops = 0;
    for (const Dag::TangentOptions& options : tangent_options) {
      const std::vector<std::vector<ex>> J = dag.jacobian(ys, xs, options);
      matrix dq(n, n), dqd(n, n);
      for (unsigned r = 0; r < n; ++r) {
        for (unsigned k = 0; k < n; ++k) dqd(r, k) = J[r][k];
        for (unsigned k = ov; k < n; ++k) dq(r, k) = J[r][n + k - ov];
      }
      const int ops = request.cost({{Quantity("dq", dq), Quantity("dqd", dqd)}, ""});
      if (!best || ops < best_ops) best = std::pair{dq, dqd}, best_ops = ops;
    }
    auto [dq, dqd] = *best;
    for (unsigned r = 0; r < n; ++r) {
      if (model.floating_base) {
        const matrix& gb = eq.gravity_base;
        const matrix dvd = model::vec3(dag.diff(t(r, 0), eq.qdd[3]), dag.diff(t(r, 0), eq.qdd[4]), dag.diff(t(r, 0), eq.qdd[5]));
        // [g_b]_x e_k for k = x, y, z.
        const matrix columns[3] = {model::vec3(0, gb(2, 0), -gb(1, 0)), model::vec3(-gb(2, 0), 0, gb(0, 0)),
                                   model::vec3(gb(1, 0), -gb(0, 0), 0)};
        for (unsigned k = 0; k < 3; ++k) dq(r, k) = dag.node(-detail::dot(dvd, columns[k]));
      }
    }
    return std::pair{dq, dqd};
  };
  // Newton-Euler's tau as rows: the program with the fewest operations.
  std::optional<Dag::TangentProgram> tau_rows;
  // The rows with the entries (r, k) of d/d q (output 0) and d/d qd (output 1) as lanes of row
  // of[r]: those within its width (the others are zero).
  const auto as_rows = [&](const std::vector<Dag::TangentProgram::Row>& rows, const std::vector<int>& of,
                           const std::vector<unsigned>& lane) {
    TangentRows with{rows, {}};
    add_lane_entries(with, 1, of, {lane.begin(), lane.begin() + n});
    add_lane_entries(with, 0, of, {lane.begin() + n, lane.end()});
    return with;
  };
  if (request.tangent_rows && !model.floating_base && derivatives) {
    int best_ops = 0;
    for (Dag::TangentOptions options : tangent_options) {
      options.group = 4;
      Dag::TangentProgram candidate = dag.tangent_program(ys_ne, xs, options);
      const int ops = request.cost({{Quantity("dq", matrix(n, n)), Quantity("dqd", matrix(n, n))},
                                    as_rows(candidate.rows, candidate.outputs, candidate.lane), ""});
      if (!tau_rows || ops < best_ops) tau_rows = std::move(candidate), best_ops = ops;
    }
  }
  // The scalar path's d tau/d q and d tau/d qd, for both schedules' inverse_dynamics_derivatives
  // and for forward_dynamics_derivatives.
  std::optional<std::pair<matrix, matrix>> ne_derivatives;
  if (derivatives && tau_rows) {
    add("inverse_dynamics_derivatives", {{{Quantity("dtau_dq", matrix(n, n)), Quantity("dtau_dqd", matrix(n, n))},
                                          as_rows(tau_rows->rows, tau_rows->outputs, tau_rows->lane),
                                          newton_euler}});
  } else if (derivatives) {
    const auto [dq_lagrange, dqd_lagrange] = model.floating_base ? std::pair{matrix(n, n), matrix(n, n)} : tau_derivatives(eq.tau);
    ne_derivatives = tau_derivatives(eq.tau_newton_euler);
    const auto& [dq_ne, dqd_ne] = *ne_derivatives;
    add("inverse_dynamics_derivatives",
        schedules({{Quantity("dtau_dq", dq_lagrange), Quantity("dtau_dqd", dqd_lagrange)}, lagrange},
                  {{Quantity("dtau_dq", dq_ne), Quantity("dtau_dqd", dqd_ne)}, newton_euler}));
  }
  if (request.forward_dynamics && wanted({"forward_dynamics_derivatives"})) {
    // d qdd/d x = -M^-1 d tau/d x at qdd = forward_dynamics(q, qd, tau), and d qdd/d tau = M^-1:
    // the derivatives of tau with its qdd replaced by forward dynamics' nodes, through the same
    // LDL^T of M (as rows, -M^-1 of the rows).
    std::vector<Schedule> candidates;
    // Newton-Euler's tau with its M or with the composite-rigid-body M. Lagrange's M and tau are
    // not tried: each candidate costs 3n solves of generation time, and theirs was the cheaper
    // only for robots/planar_rp (54 operations against 72).
    for (const matrix* M_of : {static_cast<const matrix*>(&M_ne), &M_crb}) {
      const std::string schedule = M_of == &M_crb ? crb_ne : "M, c + g: " + newton_euler;
      const matrix& M = *M_of;
      for (unsigned k = 0; k < n; ++k) b(k, 0) = dag.node(tau_in[k] - h_ne(k, 0));
      const std::optional<matrix> qdd = solve(M, b);
      if (!qdd) continue;  // a zero pivot; with M's pivots nonzero, every solve below succeeds
      GiNaC::exmap at_qdd;
      for (unsigned k = 0; k < n; ++k) at_qdd[eq.qdd[k]] = (*qdd)(k, 0);
      matrix out_q(n, n), out_qd(n, n), out_tau(n, n);
      for (unsigned c = 0; c < n; ++c) {
        matrix unit(n, 1);
        unit(c, 0) = 1;
        const matrix x_tau = *solve(M, unit);
        for (unsigned r = 0; r < n; ++r) out_tau(r, c) = x_tau(r, 0);
      }
      if (tau_rows) {
        // The rows' coefficients at forward dynamics' qdd, then -M^-1 of the rows.
        Dag::TangentProgram t = *tau_rows;
        std::vector<ex> coefficients;
        for (const auto& row : t.rows) {
          for (const auto& term : row.terms) coefficients.push_back(term.first);
          for (const auto& lane : row.lanes) coefficients.push_back(lane.first);
        }
        const std::vector<ex> at = dag.substitute(coefficients, at_qdd);
        std::size_t next = 0;
        for (auto& row : t.rows) {
          for (auto& term : row.terms) term.first = at[next++];
          for (auto& lane : row.lanes) lane.first = at[next++];
        }
        const std::optional<std::vector<int>> x = solve_rows(dag, M, t.outputs, t.rows, !model.is_chain());
        if (!x) continue;
        candidates.push_back({{Quantity("dqdd_dq", out_q), Quantity("dqdd_dqd", out_qd),
                               Quantity("dqdd_dtau", out_tau)},
                              as_rows(t.rows, *x, t.lane),
                              schedule});
        continue;
      }
      const auto& [dq_ne, dqd_ne] = *ne_derivatives;
      for (unsigned c = 0; c < n; ++c) {
        std::vector<ex> column;
        for (unsigned r = 0; r < n; ++r) column.push_back(dq_ne(r, c));
        for (unsigned r = 0; r < n; ++r) column.push_back(dqd_ne(r, c));
        const std::vector<ex> at = dag.substitute(column, at_qdd);
        matrix rhs_q(n, 1), rhs_qd(n, 1);
        for (unsigned r = 0; r < n; ++r) rhs_q(r, 0) = -at[r], rhs_qd(r, 0) = -at[n + r];
        const matrix x_q = *solve(M, rhs_q), x_qd = *solve(M, rhs_qd);
        for (unsigned r = 0; r < n; ++r) out_q(r, c) = x_q(r, 0), out_qd(r, c) = x_qd(r, 0);
      }
      candidates.emplace_back(std::vector<Quantity>{Quantity("dqdd_dq", out_q), Quantity("dqdd_dqd", out_qd),
                                                      Quantity("dqdd_dtau", out_tau)},
                              schedule);
    }
    if (!candidates.empty()) add("forward_dynamics_derivatives", std::move(candidates));
  }

  add("center_of_mass", {{Quantity("com", eq.center_of_mass), ""}});

  // sum_k dx/dq_k qd_k over the joints' coordinates: x's rate at fixed qd, the base's pose held.
  const auto along_joints = [&](const ex& x) {
    ex rate = 0;
    for (unsigned k = ov; k < n; ++k) rate += dag.diff(x, eq.q[k - ov + oq]) * eq.qd[k];
    return rate;
  };
  // Read in {0}, what the structured form has in {b}'s axes: x = R_0b x_b.
  const auto in_0 = [&](const matrix& x_b) { return dag.node(eq.R_0b.mul(x_b)); };
  // The momentum about the centre of mass from the one about {b}'s origin (B qd, and its rate at
  // qdd = 0): the moment less c_b x the force, the force as it is, both turned into {0} (Orin,
  // Goswami and Lee's A_G, from the composite inertias). The rate of c adds v_G x m v_G = 0.
  const auto about_com = [&](const matrix& rows) {
    matrix moved(6, rows.cols());
    for (unsigned k = 0; k < rows.cols(); ++k) {
      const matrix moment = model::vec3(rows(0, k), rows(1, k), rows(2, k)), force = model::vec3(rows(3, k), rows(4, k), rows(5, k));
      const matrix angular = in_0(dag.node(moment.sub(detail::cross(eq.com_b, force)))), linear = in_0(force);
      for (unsigned r = 0; r < 3; ++r) moved(r, k) = angular(r, 0), moved(r + 3, k) = linear(r, 0);
    }
    return moved;
  };
  if (wanted({"center_of_mass_jacobian", "centroidal_momentum_matrix"})) {
    const matrix A_G = about_com(eq.momentum_rows);
    // J_com: A_G's linear rows over the total mass.
    matrix J_com(3, n);
    if (!eq.total_mass.is_zero()) {
      const ex inverse_mass = dag.node(1 / eq.total_mass);
      for (unsigned r = 0; r < 3; ++r)
        for (unsigned k = 0; k < n; ++k) J_com(r, k) = dag.node(A_G(r + 3, k) * inverse_mass);
    }
    add("center_of_mass_jacobian", {{Quantity("J_com", J_com), ""}});
    add("centroidal_momentum_matrix", {{Quantity("A_G", A_G), ""}});
  }
  if (wanted({"centroidal_momentum_bias"})) add("centroidal_momentum_bias", {{Quantity("Adot_qd", about_com(eq.momentum_rate)), ""}});
  // A point's velocity x_b in {b}'s axes, linear in qd: its Jacobian R_0b dx_b/dqd, and its rate
  // at qdd = 0 (the bias Jdot qd), R_0b (omega_b x x_b + sum over the joints' coordinates
  // dx_b/dq_k qd_k), as the base's pose is not a variable of the DAG.
  const auto jacobian_in_0 = [&](const matrix& x_b) {
    matrix J(3, n);
    for (unsigned r = 0; r < 3; ++r)
      for (unsigned k = 0; k < n; ++k) J(r, k) = dag.diff(x_b(r, 0), eq.qd[k]);
    return in_0(J);
  };
  const auto rate_in_0 = [&](const matrix& x_b) {
    matrix rate = detail::cross(eq.omega_b, x_b);
    for (unsigned r = 0; r < 3; ++r) rate(r, 0) = dag.node(rate(r, 0) + along_joints(x_b(r, 0)));
    return in_0(rate);
  };

  // Per tip frame: T_{0,tip}; J_b = dV_tip/dqd (V_tip linear in qd); J_s = Ad_{T_{0,tip}} J_b;
  // Jdot_b qd = sum_k dV_tip/dq_k qd_k over the joints (J_b does not depend on a base's pose).
  const bool tip_functions = wanted({"tip_pose", "body_jacobian", "space_jacobian", "body_jacobian_dot_times_qd"});
  for (const StructuredEquations::TipKinematics& tip : eq.tip_kinematics) {
    if (!tip_functions) break;
    matrix T(4, 4), J_b(6, n), J_s(6, n), bias(6, 1);
    for (unsigned r = 0; r < 3; ++r) {
      for (unsigned k = 0; k < 3; ++k) T(r, k) = tip.R(r, k);
      T(r, 3) = tip.p(r, 0);
    }
    T(3, 3) = 1;
    for (unsigned r = 0; r < 6; ++r) {
      for (unsigned k = 0; k < n; ++k) J_b(r, k) = dag.diff(tip.V(r, 0), eq.qd[k]);
      bias(r, 0) = dag.node(along_joints(tip.V(r, 0)));
    }
    for (unsigned k = 0; k < n; ++k) {
      const matrix w = model::vec3(J_b(0, k), J_b(1, k), J_b(2, k)), v = model::vec3(J_b(3, k), J_b(4, k), J_b(5, k));
      const matrix w_s = dag.node(tip.R.mul(w));
      const matrix v_s = dag.node(tip.R.mul(v).add(detail::cross(tip.p, w_s)));
      for (unsigned r = 0; r < 3; ++r) J_s(r, k) = w_s(r, 0), J_s(r + 3, k) = v_s(r, 0);
    }
    add("tip_pose", {{Quantity("T", T), ""}});
    add("body_jacobian", {{Quantity("J_b", J_b), ""}});
    add("space_jacobian", {{Quantity("J_s", J_s), ""}});
    add("body_jacobian_dot_times_qd", {{Quantity("Jdot_qd", bias), ""}});
  }
  // Per tip frame, the point at its origin: its velocity in {0} is J_c qd, its acceleration
  // J_c qdd + Jdot_c qd.
  if (!wanted({"contact_jacobian", "contact_jacobian_dot_times_qd"})) return out;
  for (const matrix& v_b : eq.tip_velocity_b) {
    add("contact_jacobian", {{Quantity("J_c", jacobian_in_0(v_b)), ""}});
    add("contact_jacobian_dot_times_qd", {{Quantity("Jdot_qd", rate_in_0(v_b)), ""}});
  }
  return out;
}

std::optional<Singularity> find_singularity(const model::Model& model, const StructuredEquations& eq) {
  const auto n = static_cast<unsigned>(model.nv());
  const int ov = model.nv() - model.coordinates();
  if (model.dof() == 0) return std::nullopt;
  std::vector<ex> M_entries;
  for (unsigned r = 0; r < n; ++r)
    for (unsigned k = 0; k < n; ++k) M_entries.push_back(eq.M(r, k));
  Singularity s;
  // The pivots' velocity entries as joints: a floating base's six pivots vanish only for a robot
  // without mass, which the joints' entries then show too.
  for (const int k : singular_pivots(eq.dag, M_entries, n, model, model.defaults()))
    if (k >= ov) s.joints.push_back(model.independent_joint(k - ov));
  if (s.joints.empty()) return std::nullopt;
  // Singular at other parameter values too (each moved off its default)? Then it is structural.
  GiNaC::exmap moved;
  for (const auto& p : model.parameters) moved[p.symbol] = p.value == 0 ? 0.71 : 1.37 * p.value;
  s.every_parameter = model.parameters.empty() || !singular_pivots(eq.dag, M_entries, n, model, moved).empty();
  s.text = singular_text(model, s.joints);
  return s;
}

}  // namespace eomgen::symbolic
