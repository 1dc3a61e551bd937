#include "topo/cycle_reference.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace topo {

namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("CycleTiming: " + message);
}

// The largest delay the board's slow-control delay inputs hold.
constexpr int delay_input_max = TimingContract::max_input_delay_cycles;

}  // namespace

void validate_cycle_timing(const CycleTiming& t) {
  require(t.period_ps > 0, "period_ps must be positive, got " + std::to_string(t.period_ps));
  require(t.cycles_per_age_unit >= 1, "cycles_per_age_unit must be at least 1, got " +
                                          std::to_string(t.cycles_per_age_unit));
  require(t.window_cycles >= 1,
          "window_cycles must be at least 1, got " + std::to_string(t.window_cycles));
  require(t.coincidence_cycles >= 0,
          "coincidence_cycles must not be negative, got " + std::to_string(t.coincidence_cycles));
  require(t.busy_cycles >= t.coincidence_cycles + t.window_cycles,
          "busy_cycles (" + std::to_string(t.busy_cycles) +
              ") must be >= coincidence_cycles + window_cycles (" +
              std::to_string(t.coincidence_cycles) + " + " + std::to_string(t.window_cycles) +
              "), otherwise two pairs could form in one step");
  require(t.veto_hold_cycles >= 1,
          "veto_hold_cycles must be at least 1, got " + std::to_string(t.veto_hold_cycles));
  require(t.max_delay_cycles >= 0 && t.max_delay_cycles <= delay_input_max,
          "max_delay_cycles must be within 0.." + std::to_string(delay_input_max) + ", got " +
              std::to_string(t.max_delay_cycles));
  require(t.decision_latency_cycles == t.window_cycles,
          "decision_latency_cycles (" + std::to_string(t.decision_latency_cycles) +
              ") must equal window_cycles (" + std::to_string(t.window_cycles) +
              "): TIMING.md shows a decision W steps after the later edge step");
}

CycleReference::CycleReference(const Tables& tables, const CycleTiming& timing)
    : tables_(tables), timing_(timing) {
  validate_cycle_timing(timing_);
  clear();
}

void CycleReference::clear() {
  for (Telescope* t : {&m1_, &m2_}) {
    *t = Telescope{};
    t->history.assign(static_cast<std::size_t>(timing_.max_delay_cycles) + 1, TelescopeLines{});
  }
  controls_ = RawInputs{};
  az_age_ = AzAge{};
  decision_queue_.clear();
  veto_counter_ = 0;
}

BoardOutputs CycleReference::step(const RawInputs& in) {
  last_decision_.reset();
  BoardOutputs out;
  if (in.reset) {
    clear();
    ++step_;
    return out;
  }
  if (in.mode > 3) {
    throw std::invalid_argument("RawInputs.mode is 2 bits, got " + std::to_string(in.mode));
  }
  for (unsigned d : {in.m1_delay, in.m2_delay}) {
    if (d > static_cast<unsigned>(timing_.max_delay_cycles)) {
      throw std::invalid_argument("RawInputs delay " + std::to_string(d) +
                                  " exceeds max_delay_cycles " +
                                  std::to_string(timing_.max_delay_cycles));
    }
  }

  // TIMING.md: the slow-control inputs take effect one step after they are presented.
  const RawInputs ctrl = controls_;
  controls_ = in;

  advance_veto_and_show(out);

  const std::optional<Capture> c1 = advance_front_end(m1_, in.m1, ctrl.m1_delay, ctrl.m1_mask);
  const std::optional<Capture> c2 = advance_front_end(m2_, in.m2, ctrl.m2_delay, ctrl.m2_mask);
  // Both new captures count as "completed at or before this step" for either telescope.
  if (c1) m1_.unpaired.push_back(*c1);
  if (c2) m2_.unpaired.push_back(*c2);

  std::vector<DecisionTrace> formed;
  if (c1) {  // MAGIC-I's capture is matched first
    if (auto pair = try_pair(m1_, c1->edge_step, m2_, true)) formed.push_back(*pair);
  }
  if (c2) {
    if (auto pair = try_pair(m2_, c2->edge_step, m1_, false)) formed.push_back(*pair);
  }
  if (formed.size() > 1) {
    throw std::logic_error("CycleReference: two pairs formed at step " + std::to_string(step_) +
                           "; the timing configuration allows it (busy_cycles < "
                           "coincidence_cycles + window_cycles?)");
  }
  for (DecisionTrace& pair : formed) {
    decide_pair(pair, ctrl, az_age_.stale);  // the status shown before this step
    decision_queue_.push_back(pair);
  }
  advance_az_age(ctrl);
  out.az_stale = az_age_.stale;

  drop_stale(m1_);
  drop_stale(m2_);
  ++step_;
  return out;
}

// The decision registered at the previous step is shown now; the veto counter counts down and
// is reloaded by every decision (the line carries the latest one).
void CycleReference::advance_veto_and_show(BoardOutputs& out) {
  if (veto_counter_ > 0) --veto_counter_;
  if (!decision_queue_.empty() && decision_queue_.front().pair_step + 1 == step_) {
    DecisionTrace d = decision_queue_.front();
    decision_queue_.pop_front();
    d.shown_step = step_;
    out.decision_valid = true;
    out.accept = d.accept;
    out.decision_m1 = d.m1;
    out.decision_m2 = d.m2;
    veto_counter_ = d.accept ? 0 : timing_.veto_hold_cycles;
    last_decision_ = d;
  }
  out.veto = veto_counter_ > 0;
}

std::optional<CycleReference::Capture> CycleReference::advance_front_end(Telescope& t,
                                                                         const TelescopeLines& raw,
                                                                         unsigned delay,
                                                                         const Pattern& mask) {
  const TelescopeLines z = synchronize(t, raw);
  const TelescopeLines v = delay_line(t, z, delay);
  const bool edge = v.l1 && !t.previous_l1;
  t.previous_l1 = v.l1;

  if (edge && !is_busy(t)) {
    t.open = Capture{step_, step_ - 2 - static_cast<std::int64_t>(delay), Pattern{}, false};
    t.busy_since = step_;
  }
  if (!t.open) return std::nullopt;
  t.open->pattern |= v.mc & ~mask;  // masked macrocells never enter a pattern
  if (step_ < t.open->edge_step + timing_.window_cycles - 1) return std::nullopt;
  Capture done = *t.open;
  done.complete = true;
  t.open.reset();
  return done;
}

// z[n] = x[n-2]: the value leaving the second flip-flop.
TelescopeLines CycleReference::synchronize(Telescope& t, const TelescopeLines& raw) const {
  const TelescopeLines z = t.sync2;
  t.sync2 = t.sync1;
  t.sync1 = raw;
  return z;
}

// v[n] = z[n-d]: a shift register with a tap selected by the current delay input.
TelescopeLines CycleReference::delay_line(Telescope& t, const TelescopeLines& z,
                                          unsigned delay) const {
  t.history.push_front(z);
  t.history.pop_back();
  return t.history.at(delay);
}

// Busy for steps e .. e+B-1 after a capture started at edge step e.
bool CycleReference::is_busy(const Telescope& t) const {
  return t.busy_since && step_ < *t.busy_since + timing_.busy_cycles;
}

std::optional<DecisionTrace> CycleReference::try_pair(Telescope& own, std::int64_t own_edge,
                                                      Telescope& other, bool own_is_m1) {
  auto mine = std::find_if(own.unpaired.begin(), own.unpaired.end(),
                           [&](const Capture& c) { return c.edge_step == own_edge; });
  if (mine == own.unpaired.end()) return std::nullopt;  // already taken this step

  // The other telescope's list is in edge-step order, so the first match is the earliest.
  auto partner = std::find_if(other.unpaired.begin(), other.unpaired.end(), [&](const Capture& c) {
    const std::int64_t diff = c.edge_step - own_edge;
    return diff <= timing_.coincidence_cycles && -diff <= timing_.coincidence_cycles;
  });
  if (partner == other.unpaired.end()) return std::nullopt;

  const Capture& c1 = own_is_m1 ? *mine : *partner;
  const Capture& c2 = own_is_m1 ? *partner : *mine;
  DecisionTrace trace;
  trace.pair_step = step_;
  trace.m1_edge_step = c1.edge_step;
  trace.m2_edge_step = c2.edge_step;
  trace.m1_source_step = c1.source_step;
  trace.m2_source_step = c2.source_step;
  trace.m1 = c1.pattern;
  trace.m2 = c2.pattern;
  own.unpaired.erase(mine);
  other.unpaired.erase(partner);
  return trace;
}

// A capture with edge step e can still be chosen by a capture of the other telescope completing
// later, whose edge step is at least step+2-W; it is useless once that exceeds e + C.
void CycleReference::drop_stale(Telescope& t) const {
  const std::int64_t last_useful = timing_.coincidence_cycles + timing_.window_cycles - 1;
  auto stale = [&](const Capture& c) { return c.edge_step + last_useful <= step_; };
  t.unpaired.erase(std::remove_if(t.unpaired.begin(), t.unpaired.end(), stale), t.unpaired.end());
}

// TIMING.md step 10: a tick every millisecond since reset; a write in force restarts the age,
// which otherwise counts ticks up to its 16-bit maximum; stale once it reaches a non-zero limit.
void CycleReference::advance_az_age(const RawInputs& ctrl) {
  constexpr int age_max = 0xffff;
  const bool tick = az_age_.cycles_into_ms == timing_.cycles_per_age_unit - 1;
  az_age_.cycles_into_ms = tick ? 0 : az_age_.cycles_into_ms + 1;
  if (ctrl.az_strobe) {
    az_age_.age_ms = 0;
  } else if (tick && az_age_.age_ms < age_max) {
    ++az_age_.age_ms;
  }
  az_age_.stale = ctrl.az_timeout_ms != 0 && az_age_.age_ms >= ctrl.az_timeout_ms;
}

// TIMING.md step 8: fail open for bypass / reserved / invalid Az / an empty pattern, otherwise
// the event-level decision with the slow-control inputs in effect at the pairing step.
void CycleReference::decide_pair(DecisionTrace& trace, const RawInputs& ctrl,
                                 bool az_stale) const {
  const auto mode = static_cast<ModeCode>(ctrl.mode);
  trace.fail_open = mode == ModeCode::bypass || mode == ModeCode::reserved || !ctrl.az_valid ||
                    az_stale ||
                    trace.m1.none() || trace.m2.none();
  if (trace.fail_open) {
    trace.accept = true;
    return;
  }
  const double az_deg = ctrl.az_turn * 360.0 / 65536;
  const Mode table = mode == ModeCode::ring ? Mode::ring : Mode::az_tables;
  trace.accept = decide(tables_, trace.m1, trace.m2, az_deg, table) == Verdict::accept;
}

}  // namespace topo
