// The training loss log: a CSV with one row per optimizer step (LossLog) and its log-scale plot
// (plotLossCsv); the validation metrics' CSV (ValidationLog) and its plot.
#pragma once

#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace invd {

// The CSV log: one row per step; a resumed run drops rows after its checkpoint.
class LossLog {
 public:
  // Columns: step, epoch, lr, total, `terms`, grad_norm, samples_per_s, val_total, val_plan_l1.
  // With resume_step > 0 the rows up to it are kept from an existing log of the same header.
  LossLog(const std::string& path, const std::vector<std::string>& terms, int resume_step);

  // Appends and flushes a row; a term missing from `v`, or a validation loss < 0, stays empty.
  void row(int step, double epoch, double lr, const std::map<std::string, double>& v,
           double grad_norm, double sps, double val_total, double val_plan);

 private:
  std::string path_, header_;
  std::vector<std::string> terms_;
  std::ofstream out_;
};

// Draws loss.csv as a log-scale PNG (train total, validation, main terms). False if unreadable.
bool plotLossCsv(const std::string& csv_path, const std::string& png_path);

// The validation metrics' CSV (step, then each metric by name; dense_metrics.h): the header is
// written with the first row; a resumed run keeps the rows up to its checkpoint's step.
class ValidationLog {
 public:
  ValidationLog(const std::string& path, int resume_step);
  void row(int step, const std::map<std::string, double>& metrics);

 private:
  std::string path_;
  std::vector<std::string> kept_;  // the header and rows of a resumed run, until the first row
  bool started_ = false;
};

// Draws a validation CSV on a linear 0-1 scale, one line with markers per metric.
bool plotValidationCsv(const std::string& csv_path, const std::string& png_path);

}  // namespace invd
