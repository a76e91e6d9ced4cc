#include "nasdqn/deploy.h"

#include "checks.h"

namespace nasdqn {

Status deploy_config_validate(const DeployConfig& c) {
  return check_in_range(c.smallest_within, 0.0f, 100.0f,
                        "deploy.smallest_within must be finite and in [0, 100] (percent; 0 = off)");
}

}  // namespace nasdqn
