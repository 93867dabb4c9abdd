// Multiplexing: which signal's raw value selects each multiplexed signal.
//   simple:   one "M" signal; "mN" signals are present when it reads N;
//   extended: SG_MUL_VAL_ MSG SIGNAL MULTIPLEXOR LO-HI[, LO-HI]... names the
//             multiplexor and its values for each signal; a multiplexor may
//             itself be multiplexed ("mNM"), so multiplexors form a tree.
// What cannot be resolved (two M without SG_MUL_VAL_, a multiplexor that
// does not exist, is not an integer or selects itself) stops the message
// from being decoded, with a warning. Signals are found through the
// message's name index and the tree is ordered in one pass, so a message's
// multiplexing costs time linear in its signals, however long its chains.
#include "canlog/dbc_build.hpp"
#include "canlog/signal_steps.hpp"
#include "common/printable.hpp"

namespace kingpin::host {

bool multiplexors_first(const std::vector<DbcSignal>& signals, std::vector<int>& order,
                        int& in_loop) {
  enum : char { unseen, on_path, placed };
  std::vector<char> state(signals.size(), unseen);
  std::vector<int> path;
  order.clear();
  order.reserve(signals.size());
  for (size_t k = 0; k < signals.size(); ++k) {
    // Up the chain from k to the first signal placed (or the top), then
    // place that path top first.
    path.clear();
    int at = static_cast<int>(k);
    while (at >= 0 && state[static_cast<size_t>(at)] == unseen) {
      count_signal_steps();
      state[static_cast<size_t>(at)] = on_path;
      path.push_back(at);
      at = signals[static_cast<size_t>(at)].multiplexor_index;
    }
    if (at >= 0 && state[static_cast<size_t>(at)] == on_path) {
      in_loop = at;
      return false;
    }
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      state[static_cast<size_t>(*it)] = placed;
      order.push_back(*it);
    }
  }
  return true;
}

void resolve_multiplexing(DbcBuild& b, DbcMessage& m,
                          const std::vector<const PendingMultiplex*>& entries) {
  std::vector<int> top;  // M: multiplexors that are not multiplexed themselves
  for (size_t k = 0; k < m.signals.size(); ++k)
    if (m.signals[k].is_multiplexor && !m.signals[k].mux_value) top.push_back(static_cast<int>(k));
  std::vector<char> explicit_entry(m.signals.size(), 0);
  for (const PendingMultiplex* e : entries) {
    const int s = b.signal_index(m, e->signal);
    const int mux = b.signal_index(m, e->multiplexor);
    if (s < 0) {
      b.problem(
          m, e->line,
          "SG_MUL_VAL_ names signal " + printable(e->signal) + ", which the message does not have");
      return;
    }
    if (mux < 0 || !m.signals[static_cast<size_t>(mux)].is_multiplexor) {
      b.problem(m, e->line,
                "SG_MUL_VAL_: " + printable(e->multiplexor) +
                    " is not a multiplexor (M or mNM) of the message");
      return;
    }
    if (explicit_entry[static_cast<size_t>(s)] != 0) {
      b.problem(m, e->line, "signal " + printable(e->signal) + " has two SG_MUL_VAL_ entries");
      return;
    }
    explicit_entry[static_cast<size_t>(s)] = 1;
    DbcSignal& signal = m.signals[static_cast<size_t>(s)];
    signal.multiplexor = e->multiplexor;
    signal.multiplexor_index = mux;
    signal.mux_ranges = e->ranges;
  }
  for (size_t k = 0; k < m.signals.size(); ++k) {
    DbcSignal& s = m.signals[k];
    if (!s.mux_value || explicit_entry[k] != 0) continue;
    // mN without SG_MUL_VAL_: the message's one M selects it.
    if (s.is_multiplexor && entries.empty()) {
      b.problem(m, s.line,
                "signal " + printable(s.name) +
                    " is a multiplexed multiplexor (mNM) without SG_MUL_VAL_");
      return;
    }
    if (top.size() != 1) {
      b.problem(m, s.line,
                "signal " + printable(s.name) + " is multiplexed (m" +
                    std::to_string(*s.mux_value) + ") but the message has " +
                    (top.empty() ? std::string("no multiplexor (M)")
                                 : std::string("several multiplexors (M)")) +
                    (entries.empty() ? "" : " and no SG_MUL_VAL_ for it"));
      return;
    }
    s.multiplexor = m.signals[static_cast<size_t>(top.front())].name;
    s.multiplexor_index = top.front();
    s.mux_ranges = {MuxRange{*s.mux_value, *s.mux_value}};
  }
  // Every multiplexor an integer, every chain ending at an unmultiplexed signal.
  for (const DbcSignal& s : m.signals) {
    if (s.multiplexor_index < 0) continue;
    const DbcSignal& mux = m.signals[static_cast<size_t>(s.multiplexor_index)];
    if (mux.type != ValueType::integer) {
      b.problem(m, s.line, "multiplexor " + printable(mux.name) + " is a float");
      return;
    }
  }
  std::vector<int> order;
  int in_loop = -1;
  if (!multiplexors_first(m.signals, order, in_loop)) {
    const DbcSignal& s = m.signals[static_cast<size_t>(in_loop)];
    b.problem(m, s.line, "the multiplexors of signal " + printable(s.name) + " form a loop");
  }
}

}  // namespace kingpin::host
