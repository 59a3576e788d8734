#include "ir/program.hpp"

#include <algorithm>
#include <set>
#include <unordered_map>

namespace eomgen::ir {

using GiNaC::ex;

namespace {

bool trig_of(const ex& e, const char* name) {
  return GiNaC::is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_name() == name;
}

}  // namespace

Program lower(const Routine& r) {
  const bool interleaved = r.ops().total() > interleave_above;
  // position[target]: the statement slot after which the target is assigned; after[p]: what is
  // written once slot p is (0: before any assignment).
  std::unordered_map<ex, std::size_t> position;
  for (std::size_t k = 0; k < r.assignments.size(); ++k)
    position.emplace(r.assignments[k].target, interleaved ? k + 1 : r.assignments.size());
  std::vector<std::vector<Statement>> after(r.assignments.size() + 1);
  const auto ready_after = [&](const ex& e) {
    std::size_t ready = 0;
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
      if (GiNaC::is_a<GiNaC::symbol>(*it))
        if (const auto at = position.find(*it); at != position.end()) ready = std::max(ready, at->second);
    return ready;
  };
  Program out;
  // Entries a row's lane gives are written with the row.
  std::set<std::tuple<std::size_t, unsigned, unsigned>> from_rows;
  for (const Rows::Entry& e : r.rows.entries)
    if (r.outputs.at(e.output).symmetric)
      from_rows.insert({e.output, std::min(e.r, e.k), std::max(e.r, e.k)});
    else
      from_rows.insert({e.output, e.r, e.k});
  for (std::size_t n = 0; n < r.outputs.size(); ++n) {
    const Output& o = r.outputs[n];
    for (unsigned i = 0; i < o.rows; ++i)
      for (unsigned k = o.symmetric ? i : 0; k < o.cols; ++k) {
        const ex& e = o.at(i, k);
        if (e.is_zero() || from_rows.count({n, i, k})) continue;
        Statement s(Statement::Kind::store);
        s.output = n, s.r = i, s.k = k;
        after[ready_after(e)].push_back(s);
      }
    if (o.symmetric)
      for (unsigned i = 0; i < o.rows; ++i)
        for (unsigned k = i + 1; k < o.cols; ++k)
          if (!o.at(i, k).is_zero()) out.mirrors.emplace_back(n, k, i);
  }
  // A row is made where its last coefficient and source are ready, and the entries that are its
  // lanes are written after it.
  std::vector<std::size_t> row_ready(r.rows.rows.size(), 0);
  std::vector<std::vector<std::size_t>> row_entries(r.rows.rows.size());
  for (std::size_t e = 0; e < r.rows.entries.size(); ++e) row_entries[static_cast<std::size_t>(r.rows.entries[e].row)].push_back(e);
  for (std::size_t k = 0; k < r.rows.rows.size(); ++k) {
    const auto& row = r.rows.rows[k];
    std::size_t ready = 0;
    for (const auto& [c, source] : row.terms) ready = std::max({ready, ready_after(c), row_ready[static_cast<std::size_t>(source)]});
    for (const auto& [c, lane] : row.lanes) ready = std::max(ready, ready_after(c));
    row_ready[k] = ready;
    for (const std::size_t e : row_entries[k]) {
      const Rows::Entry& entry = r.rows.entries[e];
      ready = std::max(ready, ready_after(r.outputs.at(entry.output).at(entry.r, entry.k)));
    }
    after[ready].emplace_back(Statement::Kind::row, k);
    for (const std::size_t e : row_entries[k]) after[ready].emplace_back(Statement::Kind::row_entry, e);
  }
  const auto append = [&](const std::vector<Statement>& ss) { out.statements.insert(out.statements.end(), ss.begin(), ss.end()); };
  for (std::size_t k = 0; k < r.prepared.size(); ++k) out.statements.emplace_back(Statement::Kind::value, k);
  append(after[0]);
  std::size_t trig_end = 0;
  while (trig_end < r.assignments.size() &&
         (trig_of(r.assignments[trig_end].value, "sin") || trig_of(r.assignments[trig_end].value, "cos")))
    ++trig_end;
  Statement batch(Statement::Kind::sin_cos);
  std::vector<Statement> lone;
  for (std::size_t k = 0; k < trig_end; ++k) {
    const Assignment& a = r.assignments[k];
    if (k + 1 < trig_end && trig_of(a.value, "sin") && trig_of(r.assignments[k + 1].value, "cos") &&
        a.value.op(0).is_equal(r.assignments[k + 1].value.op(0))) {
      batch.pairs.push_back(k++);
      continue;
    }
    lone.emplace_back(Statement::Kind::assign, k);
  }
  if (!batch.pairs.empty()) out.statements.push_back(batch);
  append(lone);
  for (std::size_t k = 1; k <= trig_end; ++k) append(after[k]);
  for (std::size_t k = trig_end; k < r.assignments.size(); ++k) {
    out.statements.emplace_back(Statement::Kind::assign, k);
    append(after[k + 1]);
  }
  return out;
}

}  // namespace eomgen::ir
