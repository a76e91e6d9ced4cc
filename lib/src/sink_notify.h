// The one way the trainer reports to its optional sink: every callback of
// nasdqn::TrainerSink may be null, and so may the sink.
#pragma once

#include "nasdqn/records.h"

namespace nasdqn {

inline void notify_episode(const TrainerSink* sink, const EpisodeRecord& record) {
  if (sink != nullptr && sink->on_episode != nullptr) sink->on_episode(sink->context, record);
}

inline void notify_decision(const TrainerSink* sink, const DecisionRecord& record) {
  if (sink != nullptr && sink->on_decision != nullptr) sink->on_decision(sink->context, record);
}

inline void notify_update_begin(const TrainerSink* sink) {
  if (sink != nullptr && sink->on_switch_begin != nullptr) sink->on_switch_begin(sink->context);
}

inline void notify_update_end(const TrainerSink* sink) {
  if (sink != nullptr && sink->on_switch_end != nullptr) sink->on_switch_end(sink->context);
}

}  // namespace nasdqn
