// The one epsilon schedule of the library: eps <- max(eps_min, eps * decay),
// used by epsilon-greedy (per episode) and by the controller (per update).
#pragma once

namespace nasdqn {

inline float decay_epsilon(float epsilon, float decay, float floor) {
  const float decayed = epsilon * decay;
  return decayed > floor ? decayed : floor;
}

}  // namespace nasdqn
