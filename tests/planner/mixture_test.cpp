// The DAgger mixture: who drives at a given beta, that the teacher always labels, and seeded,
// deterministic perturbations.
#include "planner/mixture.h"

#include <gtest/gtest.h>

#include "planner/baselines.h"

namespace invd {
namespace {

// Straight ahead with a lateral offset that names the planner, so a test sees whose plan ran.
Plan markedPlan(double y) {
  Trajectory t;
  for (int k = 1; k <= 6; ++k) t.points.emplace_back(5.0 * k, y);
  Plan p;
  p.modes = {t};
  return p;
}

// A learner: it gets the Observation only.
class Marked : public Planner {
 public:
  explicit Marked(double y) : y_(y) {}
  std::string name() const override { return "marked"; }
  Plan plan(const Observation&) override { return markedPlan(y_); }

 private:
  double y_;
};

// A teacher: privileged, so the mixture hands it the Scene (it counts the calls).
class MarkedTeacher : public PrivilegedPlanner {
 public:
  explicit MarkedTeacher(double y, int* scene_calls = nullptr) : y_(y), calls_(scene_calls) {}
  std::string name() const override { return "marked-teacher"; }

 protected:
  Plan planWithScene(const Observation&, const Scene&) override {
    if (calls_) ++*calls_;
    return markedPlan(y_);
  }

 private:
  double y_;
  int* calls_;
};

MixturePlanner mixture(double beta, double perturb = 0, uint64_t seed = 1) {
  MixtureOptions o;
  o.beta = beta;
  o.perturb_probability = perturb;
  o.seed = seed;
  return MixturePlanner(std::make_unique<Marked>(-1.0), std::make_unique<MarkedTeacher>(1.0), o);
}

// The final lateral offset of the plans executed over n calls, 0.5 s apart.
std::vector<double> executed(MixturePlanner& m, int n) {
  std::vector<double> out;
  Scene scene;
  for (int i = 0; i < n; ++i) {
    Observation obs;
    obs.time = 0.5 * i;
    out.push_back(m.plan(obs, scene).best().points.back().y());
  }
  return out;
}

TEST(Mixture, BetaPicksWhoDrivesAndTheTeacherAlwaysLabels) {
  MixturePlanner all_teacher = mixture(1.0);
  for (double y : executed(all_teacher, 20)) EXPECT_DOUBLE_EQ(y, 1.0);
  MixturePlanner all_learner = mixture(0.0);
  int labels = 0;
  all_learner.on_plan = [&](const MixtureCall& c) {
    EXPECT_DOUBLE_EQ(c.teacher.best().points.back().y(), 1.0);  // the label is the teacher's
    EXPECT_FALSE(c.teacher_drove);
    ++labels;
  };
  for (double y : executed(all_learner, 20)) EXPECT_DOUBLE_EQ(y, -1.0);
  EXPECT_EQ(labels, 20);
  MixturePlanner half = mixture(0.5);
  executed(half, 400);
  EXPECT_NEAR(half.teacherCalls() / 400.0, 0.5, 0.08);
}

TEST(Mixture, PerturbationsAreSeededAndDeterministic) {
  MixturePlanner a = mixture(1.0, 0.2, 7), b = mixture(1.0, 0.2, 7), c = mixture(1.0, 0.2, 8);
  const auto ya = executed(a, 100), yb = executed(b, 100), yc = executed(c, 100);
  EXPECT_EQ(ya, yb);
  EXPECT_NE(ya, yc);
  EXPECT_GT(a.perturbedCalls(), 10);
  EXPECT_LT(a.perturbedCalls(), 90);
  int off = 0;
  for (double y : ya) {
    off += std::abs(y - 1.0) > 1e-9;
    EXPECT_LE(std::abs(y - 1.0), 2.0 + 30.0 * std::sin(0.35) + 0.1);  // offset + turn
  }
  EXPECT_EQ(off, a.perturbedCalls()) << "a perturbed call executes a changed plan";
  // The perturbation schedule does not depend on beta.
  MixturePlanner d = mixture(0.3, 0.2, 7);
  executed(d, 100);
  EXPECT_EQ(d.perturbedCalls(), a.perturbedCalls());
}

TEST(Mixture, OffsetPlanShiftsAndTurns) {
  Plan p;
  p.modes = {Trajectory{{{5, 0}, {10, 0}}, 1.0}};
  const Plan shifted = offsetPlan(p, 2.0, 0.0);
  EXPECT_DOUBLE_EQ(shifted.best().points[0].y(), 1.0);
  EXPECT_DOUBLE_EQ(shifted.best().points[1].y(), 2.0);
  const Plan turned = offsetPlan(p, 0.0, M_PI / 2);
  EXPECT_NEAR(turned.best().points[1].x(), 0.0, 1e-12);
  EXPECT_NEAR(turned.best().points[1].y(), 10.0, 1e-12);
}

TEST(Mixture, RefusesATeacherThatCannotLabel) {
  MixtureOptions o;
  EXPECT_THROW(
      MixturePlanner(std::make_unique<Marked>(0), std::make_unique<ConstantVelocityPlanner>(), o),
      std::invalid_argument);  // not privileged
  EXPECT_THROW(
      MixturePlanner(std::make_unique<Marked>(0), std::make_unique<SumoExpertPlanner>(), o),
      std::invalid_argument);  // does not plan
  o.beta = 1.5;
  EXPECT_THROW(MixturePlanner(std::make_unique<Marked>(0), std::make_unique<MarkedTeacher>(0), o),
               std::invalid_argument);
}

TEST(Mixture, IsPrivilegedAndHandsTheSceneToTheTeacherOnly) {
  int teacher_scenes = 0;
  MixturePlanner m(std::make_unique<Marked>(-1.0),
                   std::make_unique<MarkedTeacher>(1.0, &teacher_scenes), MixtureOptions{});
  EXPECT_TRUE(m.privileged());
  EXPECT_THROW(m.plan(Observation{}), std::logic_error);  // a privileged planner needs the Scene
  EXPECT_EQ(executed(m, 4).size(), 4u);
  EXPECT_EQ(teacher_scenes, 4);  // the teacher labels every call from the Scene
}

}  // namespace
}  // namespace invd
