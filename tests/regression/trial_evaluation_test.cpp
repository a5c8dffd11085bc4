// A trial evaluation (one the integrator will not establish) finds the same accelerations as an
// establishing one, bit for bit, and leaves the memory to commit and the records (with the
// segments' accelerations and orientations that a step records) alone; an
// established one off the print times writes what a printed one does but the interactions: the
// sample run at its mid-crash state (t = 0.065 s, 28 pairs touching, the head at its neck stop).
#include <gtest/gtest.h>

#include "hsri3d/deck/deck.h"
#include "hsri3d/integration/integrator.h"
#include "hsri3d/simulation/occupant_system.h"

namespace hsri3d {
namespace {

struct MidCrash {
  Model model;
  Vec12 z, zd;
  ForceMemory memory;  // the memory committed by the last established point
};

MidCrash mid_crash() {
  MidCrash c{read_deck_file(std::string(HSRI3D_SOURCE_DIR) + "/examples/a045.deck").decks.at(0),
             {},
             {},
             {}};
  const ThreeSegmentOccupant occupant(c.model);
  State state = State::initial(occupant);
  OccupantSystem dynamics(occupant, state.occupant);
  Integrator integrator(
      dynamics,
      IntegratorSettings::from_controls(c.model.controls, c.model.effective_time_epsilon()),
      state.integration);
  integrator.start(0.0, occupant.initial_z(), occupant.initial_zd());
  while (integrator.time() < 0.065 - c.model.effective_time_epsilon()) integrator.step();
  c.z = integrator.z();
  c.zd = integrator.zd();
  c.memory = state.occupant.memory;
  return c;
}

// Records nobody would write: a trial evaluation must leave them as they are.
void fill_with_marks(ForceMemory& next, Evaluation& ev) {
  for (InteractionMemory& m : next.interactions) m.law.permanent_set = -123.0;
  for (LoadDeflectionMemory& b : next.belts) b.permanent_set = -123.0;
  ev.contacts.interactions.assign(1, InteractionState{});
  ev.contacts.interactions[0].force = -123.0;
  ev.contacts.negative_set_warnings.assign(1, {-1, -1});
  ev.belt_warnings.assign(1, -1);
  ev.vehicle.sigma[0] = -123.0;
  for (int s = 0; s < kSegments; ++s) {
    ev.cg_acceleration[s].setConstant(-123.0);
    ev.angular_acceleration_b[s].setConstant(-123.0);
    ev.orientation[s].setConstant(-123.0);
  }
}

// One evaluation at the mid-crash state from its committed memory, into a memory to commit and
// an evaluation of its own (filled with marks first when `marked`, to see what it leaves alone).
struct Evaluated {
  ForceMemory next;
  Evaluation ev;
};
Evaluated evaluate(const ThreeSegmentOccupant& occupant, const MidCrash& c,
                   EvaluationPurpose purpose, bool marked, DebugSink* debug = nullptr) {
  Evaluated r{occupant.initial_memory(), {}};
  if (marked) fill_with_marks(r.next, r.ev);
  OccupantWorkspace ws;
  occupant.evaluate(0.065, c.z, c.zd, c.memory, r.next, r.ev, ws, debug, purpose);
  return r;
}

TEST(TrialEvaluation, SameAccelerationsAsEstablishingWithoutItsMemoryOrRecords) {
  const MidCrash c = mid_crash();
  const ThreeSegmentOccupant occupant(c.model);

  const auto [next_established, established] =
      evaluate(occupant, c, EvaluationPurpose::Printed, false);
  ASSERT_EQ(established.contacts.interactions.size(), 28u) << "pairs touching at 0.065 s";
  ASSERT_GT(established.joints[0].stop_moment.norm(), 0.0) << "the head at its neck stop";

  const auto [next_trial, trial] = evaluate(occupant, c, EvaluationPurpose::Trial, true);

  // The accelerations and every share of Q, bit for bit.
  for (int k = 0; k < kDof; ++k) {
    EXPECT_EQ(trial.zdd[k], established.zdd[k]) << "zdd " << k;
    EXPECT_EQ(trial.QC[k], established.QC[k]) << "Q_C " << k;
    EXPECT_EQ(trial.QB[k], established.QB[k]) << "Q_B " << k;
    EXPECT_EQ(trial.QJ[k], established.QJ[k]) << "Q_J " << k;
  }
  // The memory to commit and the records are left alone, the recording's accelerations and
  // orientations too (an established point's alone are recorded).
  for (const InteractionMemory& m : next_trial.interactions) EXPECT_EQ(m.law.permanent_set, -123.0);
  for (const LoadDeflectionMemory& b : next_trial.belts) EXPECT_EQ(b.permanent_set, -123.0);
  ASSERT_EQ(trial.contacts.interactions.size(), 1u);
  EXPECT_EQ(trial.contacts.interactions[0].force, -123.0);
  EXPECT_EQ(trial.contacts.negative_set_warnings.size(), 1u);
  EXPECT_EQ(trial.belt_warnings.size(), 1u);
  EXPECT_EQ(trial.vehicle.sigma[0], -123.0);
  EXPECT_NE(established.vehicle.sigma[0], -123.0);
  EXPECT_EQ(established.vehicle.sigma[0], VehicleMotion(c.model).at(0.065).sigma[0]);
  for (int s = 0; s < kSegments; ++s) {
    EXPECT_EQ(trial.cg_acceleration[s], Vec3::Constant(-123.0)) << "segment " << s;
    EXPECT_EQ(trial.angular_acceleration_b[s], Vec3::Constant(-123.0)) << "segment " << s;
    EXPECT_EQ(trial.orientation[s], Mat3::Constant(-123.0)) << "segment " << s;
  }

  // The establishing evaluation wrote a memory for every pair (none of the marks survive it).
  const auto [next_again, again] = evaluate(occupant, c, EvaluationPurpose::Printed, true);
  for (std::size_t q = 0; q < next_again.interactions.size(); ++q)
    EXPECT_EQ(next_again.interactions[q].law.permanent_set,
              next_established.interactions[q].law.permanent_set)
        << "pair " << q;
  EXPECT_EQ(again.contacts.interactions.size(), 28u);
  EXPECT_TRUE(again.belt_warnings.empty());
}

// Off a print time an established evaluation skips the from-behind pairs once they are known to
// touch and lists no interactions; everything else it writes is the printed evaluation's, bit
// for bit: the accelerations, every pair's memory to commit, each ellipsoid's force, the belts,
// the warnings.
TEST(TrialEvaluation, EstablishedOffAPrintTimeWritesAllButTheInteractions) {
  const MidCrash c = mid_crash();
  const ThreeSegmentOccupant occupant(c.model);
  const auto [next_printed, printed] = evaluate(occupant, c, EvaluationPurpose::Printed, false);
  ASSERT_EQ(printed.contacts.interactions.size(), 28u);
  int without_force = 0;  // from behind, or beyond the surface's edges
  for (const InteractionState& i : printed.contacts.interactions) without_force += i.force == 0.0;
  int touching_from_behind = 0;
  for (const InteractionMemory& m : next_printed.interactions)
    touching_from_behind += m.touching && m.from_behind;
  ASSERT_GE(touching_from_behind, 1) << "the skip must be exercised: a pair touching from behind";
  ASSERT_GE(without_force, touching_from_behind);

  const auto [next, ev] = evaluate(occupant, c, EvaluationPurpose::Established, true);
  for (int k = 0; k < kDof; ++k) {
    EXPECT_EQ(ev.zdd[k], printed.zdd[k]) << "zdd " << k;
    EXPECT_EQ(ev.QC[k], printed.QC[k]) << "Q_C " << k;
  }
  ASSERT_EQ(next.interactions.size(), next_printed.interactions.size());
  for (std::size_t q = 0; q < next.interactions.size(); ++q) {
    const InteractionMemory &a = next.interactions[q], &b = next_printed.interactions[q];
    EXPECT_EQ(a.touching, b.touching) << "pair " << q;
    EXPECT_EQ(a.from_behind, b.from_behind) << "pair " << q;
    EXPECT_EQ(a.law.phase, b.law.phase) << "pair " << q;
    EXPECT_EQ(a.law.permanent_set, b.law.permanent_set) << "pair " << q;
    EXPECT_EQ(a.law.turning_point, b.law.turning_point) << "pair " << q;
    EXPECT_EQ(a.law.unloading_zero, b.law.unloading_zero) << "pair " << q;
    EXPECT_EQ(a.law.force, b.law.force) << "pair " << q;
  }
  for (int e = 0; e < kMaxEllipsoids; ++e)
    EXPECT_EQ(ev.contacts.ellipsoid_force[e], printed.contacts.ellipsoid_force[e]) << e;
  for (int n = 0; n < kBeltSegments; ++n) {
    EXPECT_EQ(ev.belts[n].force, printed.belts[n].force) << "belt " << n;
    EXPECT_EQ(next.belts[n].permanent_set, next_printed.belts[n].permanent_set) << "belt " << n;
  }
  EXPECT_EQ(ev.contacts.negative_set_warnings, printed.contacts.negative_set_warnings);
  EXPECT_EQ(ev.belt_warnings, printed.belt_warnings);
  for (int s = 0; s < kSegments; ++s) {
    EXPECT_EQ(ev.cg_acceleration[s], printed.cg_acceleration[s]) << "segment " << s;
    EXPECT_EQ(ev.angular_acceleration_b[s], printed.angular_acceleration_b[s]) << "segment " << s;
    EXPECT_EQ(ev.orientation[s], printed.orientation[s]) << "segment " << s;
  }
  EXPECT_GT(ev.cg_acceleration[1].norm(), 1000.0) << "the head decelerating, in/s^2";
  EXPECT_TRUE(ev.contacts.interactions.empty()) << "the marks are cleared, nothing listed";
}

// With a debug sink every evaluation records, so that the printout of Table 17 is that of every
// evaluation, trials included.
class SilentSink final : public DebugSink {
 public:
  bool on(int, int) const override { return false; }
  void line(int, int, const double*, int) override {}
};

TEST(TrialEvaluation, RecordsWhenThereIsADebugSink) {
  const MidCrash c = mid_crash();
  const ThreeSegmentOccupant occupant(c.model);
  SilentSink sink;
  const auto [next, ev] = evaluate(occupant, c, EvaluationPurpose::Trial, true, &sink);
  EXPECT_EQ(ev.contacts.interactions.size(), 28u);
  for (const InteractionMemory& m : next.interactions) EXPECT_NE(m.law.permanent_set, -123.0);
  for (int s = 0; s < kSegments; ++s) EXPECT_NE(ev.cg_acceleration[s], Vec3::Constant(-123.0));
}

}  // namespace
}  // namespace hsri3d
