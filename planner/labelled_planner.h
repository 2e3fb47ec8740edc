// A privileged planner that hands out a label at every planning call (the DAgger mixture: the
// teacher's plan for the state it is in), and the interface the dataset recorder records it
// through, so that the loop needs no concrete planner.
#pragma once

#include <functional>

#include "planner/planner.h"

namespace invd {

// What one planning call did, handed to the observer (a dataset recorder).
struct MixtureCall {
  const Observation& obs;
  const Scene& scene;
  const Plan& teacher;  // the label
  bool teacher_drove;
  bool perturbed;
};

class LabelledPlanner : public PrivilegedPlanner {
 public:
  // Called at every planning call, after the label and the executed plan are known.
  std::function<void(const MixtureCall&)> on_plan;
};

}  // namespace invd
