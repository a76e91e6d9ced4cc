// The names the library gives its enumerations, which the app writes into
// files and reports read back: every value has its own, stable name.
#include <doctest/doctest.h>

#include <set>
#include <string>

#include "nasdqn/arch.h"
#include "nasdqn/controller.h"
#include "nasdqn/race.h"
#include "nasdqn/status.h"
#include "nasdqn/trainer.h"
#include "nasdqn/transfer.h"

using namespace nasdqn;

TEST_CASE("names: every status code, transfer mode, activation and race option has its own name") {
  std::set<std::string> codes;
  for (const StatusCode c : {StatusCode::kOk, StatusCode::kInvalidArgument, StatusCode::kNonFinite,
                             StatusCode::kCapacityExceeded, StatusCode::kBufferTooSmall, StatusCode::kCorruptData,
                             StatusCode::kVersionMismatch, StatusCode::kFailedPrecondition,
                             StatusCode::kInvalidObservation}) {
    codes.insert(status_code_name(c));
  }
  CHECK(codes.size() == 9u);
  CHECK(codes.count("ok") == 1u);
  CHECK(codes.count("failed_precondition") == 1u);
  CHECK(codes.count("unknown") == 0u);

  CHECK(std::string(transfer_mode_name(TransferMode::kOverlap)) == "overlap");
  CHECK(std::string(transfer_mode_name(TransferMode::kPreserve)) == "preserve");
  CHECK(std::string(transfer_mode_name(TransferMode::kDistill)) == "distill");
  CHECK(std::string(transfer_mode_name(TransferMode::kPreserveDistill)) == "preserve+distill");

  CHECK(std::string(activation_name(Activation::kRelu)) == "relu");
  CHECK(std::string(activation_name(Activation::kTanh)) == "tanh");
  CHECK(std::string(activation_name(Activation::kLeakyRelu)) == "leaky_relu");

  CHECK(std::string(score_rule_name(ScoreRule::kLatest)) == "latest");
  CHECK(std::string(score_rule_name(ScoreRule::kMean)) == "mean");
  CHECK(std::string(score_rule_name(ScoreRule::kBest)) == "best");

  CHECK(std::string(race_nomination_name(RaceNomination::kLearned)) == "learned");
  CHECK(std::string(race_nomination_name(RaceNomination::kUniform)) == "uniform");
  CHECK(std::string(race_restart_name(RaceRestart::kDistill)) == "distill");
  CHECK(std::string(race_restart_name(RaceRestart::kScratch)) == "scratch");
}
