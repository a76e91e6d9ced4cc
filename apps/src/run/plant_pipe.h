// A plant over a pipe: `nasdqn train --plant stdio` reads the plant's side
// from standard input and answers on standard output, one line each, so
// that any program can be the plant (apps/README.md, "A plant over a
// pipe", has the protocol and an example).
//
//   plant  -> trainer   plant observations=N actions=A low=.. high=.. ...  (first line)
//   trainer -> plant    ready <episodes done>
//   plant  -> trainer   reset <observation>                   an episode starts
//   trainer -> plant    action <a> [q <q0> ...]
//   plant  -> trainer   step <reward> <terminated 0|1> <truncated 0|1> <observation>
//   trainer -> plant    action <a> [q ...]   the episode goes on
//                       end                  it ended: send the next reset
//                       evaluate             it ended the training (or the last
//                                            evaluation): the next episodes
//                                            evaluate one network greedily
//                       done                 the run is over: exit
//                       stop                 the trainer stopped (interrupted)
//
// Every line the plant sends gets exactly one answer. Numbers are decimal
// or hexadecimal floats (%a); actions are integers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "nasdqn/policy.h"
#include "nasdqn/trainer.h"

namespace nasdqn_app {

struct PlantPipe {
  bool with_q = false;           // answers carry the Q-values
  nasdqn::ExternalPlantConfig plant;  // what the header declared (set once it is validated)
  std::size_t line_number = 0;   // of standard input, for error messages
  bool in_episode = false;       // a reset was read and its episode has not ended
  bool owes_answer = false;      // the last line ended an episode and awaits end/evaluate/done
  std::string error;             // what the last failed call saw
  bool bad_line = false;         // a line broke the protocol (error says which)
  bool ended = false;            // standard input ended (or a stop signal interrupted a read)
};

// Reads the header line and turns it into the settings it stands for
// ("plant=external", "external.observations=4", ...), validated by the
// caller with the rest of the configuration. Keys are the external.*
// parameters' names without the prefix; probe_low/probe_high default to
// low/high and safe_action to 0.
bool read_plant_header(PlantPipe& pipe, std::vector<std::string>* settings);

// Tells the plant where the run stands: "ready <episodes done>", or
// "evaluate" when the training is done and only the final greedy
// evaluation remains (a run resumed after the pipe ended in it).
bool pipe_ready(PlantPipe& pipe, std::uint32_t episodes_done, bool training_done);

enum class PipeStep : std::uint8_t {
  kStepped,     // one environment step was taken (*events says what it did)
  kEndOfInput,  // standard input ended (or a stop signal interrupted the read)
  kBadInput,    // a line that breaks the protocol: pipe.error says which
  kFailed,      // the answer could not be written, or the trainer refused a call
};

// One environment step over the pipe: the reset that starts an episode
// (and the action that answers it) when none is running, then one `step`
// line told to the trainer, answered with the next action unless it ended
// the episode (that answer waits for whatever comes next).
PipeStep pipe_step(PlantPipe& pipe, nasdqn::Trainer& trainer, const nasdqn::TrainerSink* sink,
                   nasdqn::StepEvents* events);

// `episodes` greedy episodes of `policy` over the pipe (policy_act_checked:
// a refused reading gets the safe action, as in deployment), their returns
// in *out. It answers the episode before it (the training's last, or the
// last of another network's evaluation) with "evaluate".
bool pipe_evaluate(PlantPipe& pipe, nasdqn::Policy& policy, std::uint32_t episodes, nasdqn::ReturnStats* out);

// The last answer: "done" (the run is over) or "stop" (interrupted); none
// when the plant has gone.
void pipe_finish(PlantPipe& pipe, const char* word);

}  // namespace nasdqn_app
