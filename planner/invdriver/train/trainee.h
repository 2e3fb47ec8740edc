// What train() needs from a model (Trainee): its module, loss terms, checkpoint format and resume
// compatibility, for InVDriver and for the ego-MLP baseline.
#pragma once

#include <torch/torch.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/invdriver/ego_mlp.h"
#include "planner/invdriver/model/config.h"
#include "planner/invdriver/train/losses.h"

namespace invd {

struct Batch;

class Trainee {
 public:
  virtual ~Trainee() = default;
  virtual torch::nn::Module& module() = 0;
  virtual std::string kind() const = 0;
  virtual std::vector<std::string> terms() const = 0;  // without "total"
  virtual bool needsImages() const = 0;
  virtual LossTerms losses(const Batch& b, bool plan_losses) = 0;
  // The validation losses, and where the model has them the counts of dense_metrics.h added to
  // `counts`.
  virtual LossTerms validationLosses(const Batch& b, std::map<std::string, double>* /*counts*/) {
    return losses(b, true);
  }
  virtual void save(const std::string& path) = 0;
  // Loads the weights of a checkpoint of the same architecture (resume).
  virtual void load(const std::string& path) = 0;
  // Starts from a checkpoint's weights (fine-tuning); returns the parameters it did not have.
  virtual std::vector<std::string> initFrom(const std::string& path) {
    load(path);
    return {};
  }
  // Loads a trained ego-MLP into the model's plan prior (InVDriver with plan_prior only).
  virtual void initPrior(const std::string&) {
    throw std::runtime_error("only an InVDriver with plan_prior has a plan prior");
  }
  virtual nlohmann::json config() const = 0;
  // Empty if a sidecar with this config can be resumed; otherwise why not.
  virtual std::string incompatibility(const nlohmann::json& config) const = 0;
};

// InVDriver ("invdriver"): the perception, prediction and planning losses; with plan_losses off
// (VAD's first stage) the total leaves every plan_* term out. Checkpoints as saveCheckpoint.
std::unique_ptr<Trainee> makeInvDriverTrainee(const InvDriverConfig& config);

// The ego-status MLP ("ego-mlp"): L1 on the valid future steps. Checkpoints as saveEgoMlp.
std::unique_ptr<Trainee> makeEgoMlpTrainee(const EgoMlpConfig& config);

// Copies into `module` every parameter and buffer whose name and shape one of the checkpoints
// has, whatever its config, later checkpoints over earlier ones (the camera InVDriver from the
// trunk's perception and the ground-truth model's prediction and planning). Returns how many
// tensors came from each checkpoint and the names that none had; throws naming a checkpoint that
// does not read.
struct PartsTaken {
  std::vector<size_t> counts;      // per checkpoint, in order
  std::vector<std::string> fresh;  // as the seed initialised them
  // "checkpoint: name" for each tensor a checkpoint has under the name in another shape.
  std::vector<std::string> reshaped;
};
PartsTaken initFromParts(torch::nn::Module& module, const std::vector<std::string>& paths);

// A fresh run's starting weights: those of the checkpoint `init_from` (Trainee::initFrom) or
// the tensors of `init_parts` (initFromParts), then the ego-MLP `prior_from` in the plan prior;
// empty paths are skipped. Returns why it failed (empty: done); unless `quiet`, tells stderr
// what it loaded.
std::string loadStartingWeights(Trainee& trainee, const std::string& init_from,
                                const std::vector<std::string>& init_parts,
                                const std::string& prior_from, bool quiet);

}  // namespace invd
