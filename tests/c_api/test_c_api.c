/* The C interface from C99: a policy from parameters in "flash" with
 * hand-computed Q-values, its blob, a blob from a trainer trained on the
 * MCU profile (policy Q-values equal the trainer's bit for bit), and the
 * status codes. Exit code 0 when every check passes. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "nasdqn/nasdqn.h"

static int g_failures = 0;
static int g_checks = 0;

#define CHECK(cond)                                                  \
  do {                                                               \
    ++g_checks;                                                      \
    if (!(cond)) {                                                   \
      ++g_failures;                                                  \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
    }                                                                \
  } while (0)

#define CHECK_OK(expr)                                                        \
  do {                                                                        \
    const int rc_ = (expr);                                                   \
    ++g_checks;                                                               \
    if (rc_ != NASDQN_OK) {                                                   \
      ++g_failures;                                                           \
      fprintf(stderr, "%s:%d: %s returned %d (%s)\n", __FILE__, __LINE__, #expr, rc_, \
              nasdqn_status_message(rc_));                                    \
    }                                                                         \
  } while (0)

static uint32_t bits(float x) {
  uint32_t b;
  memcpy(&b, &x, sizeof b);
  return b;
}

/* Static storage, as a firmware would have it. Deliberately not aligned:
 * the API aligns inside the block. */
static unsigned char g_policy_storage[4096];
static unsigned char g_policy2_storage[4096];
static unsigned char g_trainer_storage[144 * 1024];
static uint8_t g_blob[8192];

/* 1x2-relu with weights whose products and sums are exact in float:
 * W0 (3x2, row-major by input), b0 (2), W1 (2x3), b1 (3). */
static const float kParams[17] = {
    1.0f, -1.0f, 0.5f, 2.0f, 0.0f, 0.25f, /* W0 */
    0.5f, -0.25f,                         /* b0 */
    1.0f, 0.0f, -1.0f, 2.0f, 1.0f, 0.5f,  /* W1 */
    0.0f, 0.125f, 0.25f,                  /* b1 */
};

static void test_status_messages(void) {
  int code;
  for (code = NASDQN_OK; code <= NASDQN_DIVERGED; ++code) {
    const char* m = nasdqn_status_message(code);
    CHECK(m != NULL && strlen(m) > 1);
    if (code > NASDQN_OK) CHECK(strcmp(m, nasdqn_status_message(code - 1)) != 0);
  }
  CHECK(strcmp(nasdqn_status_message(NASDQN_OK), "ok") == 0);
  CHECK(strstr(nasdqn_status_message(99), "unknown") != NULL);
}

static void test_flash_policy_and_blob(void) {
  nasdqn_arch arch;
  size_t count = 0, need = 0, written = 0, need_blob = 0;
  nasdqn_policy* policy = NULL;
  nasdqn_policy* copy = NULL;
  nasdqn_arch got;
  uint32_t action = 99;
  float q[3];
  /* Observations and their Q-values, computed by hand (see kParams). */
  static const float kObs[3][3] = {{1.0f, 0.5f, -2.0f}, {0.0f, 1.0f, 1.0f}, {-1.0f, 0.0f, -4.0f}};
  static const float kQ[3][3] = {{1.75f, 0.125f, -1.5f}, {5.0f, 2.125f, 0.25f}, {0.0f, 0.125f, 0.25f}};
  static const uint32_t kAction[3] = {0, 0, 2};
  int i, j;

  arch.layers = 1;
  arch.units = 2;
  arch.activation = NASDQN_RELU;
  CHECK_OK(nasdqn_param_count(&arch, &count));
  CHECK(count == 17);
  CHECK_OK(nasdqn_policy_flash_storage_bytes(&arch, &need));
  CHECK(need <= sizeof g_policy_storage);
  CHECK(nasdqn_policy_init_flash(g_policy_storage, 8, &arch, kParams, 17, &policy) == NASDQN_BUFFER_TOO_SMALL);
  CHECK(policy == NULL);
  CHECK(nasdqn_policy_init_flash(g_policy_storage + 1, need, &arch, kParams, 16, &policy) ==
        NASDQN_INVALID_ARGUMENT);
  /* Any alignment: the size includes the padding. */
  CHECK_OK(nasdqn_policy_init_flash(g_policy_storage + 1, need, &arch, kParams, 17, &policy));
  CHECK(policy != NULL);
  if (policy == NULL) return;
  CHECK_OK(nasdqn_policy_arch(policy, &got));
  CHECK(got.layers == 1 && got.units == 2 && got.activation == NASDQN_RELU);
  for (i = 0; i < 3; ++i) {
    CHECK_OK(nasdqn_policy_act(policy, kObs[i], &action, q));
    CHECK(action == kAction[i]);
    for (j = 0; j < 3; ++j) CHECK(bits(q[j]) == bits(kQ[i][j]));
    CHECK_OK(nasdqn_policy_act(policy, kObs[i], &action, NULL));
    CHECK(action == kAction[i]);
  }
  CHECK(nasdqn_policy_act(policy, NULL, &action, q) == NASDQN_INVALID_ARGUMENT);
  /* A reading the pendulum cannot produce: refused, zero torque. */
  {
    const float bad[2][3] = {{NAN, 0.0f, 0.0f}, {1.0f, 0.0f, 9.0f}};
    for (i = 0; i < 2; ++i) {
      action = 0;
      CHECK(nasdqn_policy_act(policy, bad[i], &action, q) == NASDQN_INVALID_OBSERVATION);
      CHECK(action == NASDQN_SAFE_ACTION);
      CHECK(q[0] != q[0]); /* NaN */
    }
    /* A plant that saturates at 10 rad/s accepts 9. */
    CHECK_OK(nasdqn_policy_set_observation_limits(policy, 10.0f, 1e-3f));
    CHECK_OK(nasdqn_policy_act(policy, bad[1], &action, q));
    CHECK_OK(nasdqn_policy_set_observation_limits(policy, 8.0f, 1e-3f));
  }

  /* Its blob: size query, save, load, same answers. */
  CHECK(nasdqn_policy_to_blob(policy, NULL, 0, &need_blob) == NASDQN_BUFFER_TOO_SMALL);
  CHECK(need_blob == 28 + 8 * 3 + 4 * 17); /* header, the pendulum's box, 17 parameters */
  CHECK_OK(nasdqn_policy_to_blob(policy, g_blob, sizeof g_blob, &written));
  CHECK(written == need_blob);
  CHECK(memcmp(g_blob, "NDQNPLCY", 8) == 0);
  CHECK_OK(nasdqn_policy_blob_info(g_blob, written, &got, &need));
  CHECK(got.layers == 1 && got.units == 2);
  CHECK(need <= sizeof g_policy2_storage);
  CHECK_OK(nasdqn_policy_init_blob(g_policy2_storage, sizeof g_policy2_storage, g_blob, written, &copy));
  if (copy == NULL) return;
  for (i = 0; i < 3; ++i) {
    CHECK_OK(nasdqn_policy_act(copy, kObs[i], &action, q));
    CHECK(action == kAction[i]);
    for (j = 0; j < 3; ++j) CHECK(bits(q[j]) == bits(kQ[i][j]));
  }
  /* A damaged or truncated blob is refused and *out becomes NULL. */
  g_blob[40] ^= 0x04;
  CHECK(nasdqn_policy_init_blob(g_policy2_storage, sizeof g_policy2_storage, g_blob, written, &copy) ==
        NASDQN_CORRUPT_DATA);
  g_blob[40] ^= 0x04;
  CHECK(nasdqn_policy_init_blob(g_policy2_storage, sizeof g_policy2_storage, g_blob, written - 1, &copy) ==
        NASDQN_CORRUPT_DATA);
  /* need includes up to 63 bytes of alignment padding: 64 less is short. */
  CHECK(nasdqn_policy_init_blob(g_policy2_storage, need - 64, g_blob, written, &copy) == NASDQN_BUFFER_TOO_SMALL);
  CHECK(copy == NULL);
  CHECK_OK(nasdqn_policy_init_blob(g_policy2_storage, need, g_blob, written, &copy));
  if (copy == NULL) return;
  CHECK_OK(nasdqn_policy_act(copy, kObs[1], &action, q));
  CHECK(bits(q[0]) == bits(5.0f));
}

static void test_trainer_and_its_policy(void) {
  nasdqn_trainer_config config;
  nasdqn_trainer* trainer = NULL;
  nasdqn_trainer_progress progress;
  nasdqn_policy* policy = NULL;
  const char* message = NULL;
  size_t need = 0, written = 0;
  int ended = 0, episodes_seen = 0, rc, i, j;
  float first_return = 0.0f;

  /* The paper's preset is a few megabytes; only ask. */
  CHECK_OK(nasdqn_trainer_config_paper(&config, NASDQN_AGENT_NAS));
  CHECK(config.layer_count == 3 && config.unit_count == 3 && config.activation_count == 3);
  CHECK(config.replay_capacity == 50000 && config.batch_size == 64);
  CHECK_OK(nasdqn_trainer_storage_bytes(&config, &need));
  CHECK(need > 2800000);

  /* The MCU profile, shortened: 4 episodes of 30 steps, M = 2. */
  CHECK_OK(nasdqn_trainer_config_mcu(&config, NASDQN_AGENT_NAS));
  CHECK(config.layer_count == 2 && config.unit_count == 3 && config.activation_count == 3);
  CHECK(config.replay_capacity == 1500 && config.batch_size == 32);
  config.seed = 5;
  config.total_episodes = 4;
  config.interval_episodes = 2;
  config.horizon = 30;
  config.learning_starts = 2000; /* more than the ring holds */
  CHECK(nasdqn_trainer_config_check(&config, &message) == NASDQN_INVALID_ARGUMENT);
  CHECK(message != NULL && strstr(message, "learning_starts") != NULL);
  CHECK(nasdqn_trainer_storage_bytes(&config, &need) == NASDQN_INVALID_ARGUMENT);
  config.learning_starts = 40;
  CHECK_OK(nasdqn_trainer_config_check(&config, &message));
  CHECK(strcmp(message, "ok") == 0);
  CHECK_OK(nasdqn_trainer_storage_bytes(&config, &need));
  CHECK(need <= sizeof g_trainer_storage);
  CHECK(nasdqn_trainer_init(g_trainer_storage, need - 64, &config, &trainer) == NASDQN_BUFFER_TOO_SMALL);
  CHECK(trainer == NULL);
  CHECK_OK(nasdqn_trainer_init(g_trainer_storage + 3, need, &config, &trainer));
  if (trainer == NULL) return;
  while ((rc = nasdqn_trainer_step(trainer, &ended)) == NASDQN_OK) {
    if (ended) {
      ++episodes_seen;
      CHECK_OK(nasdqn_trainer_progress_get(trainer, &progress));
      if (episodes_seen == 1) first_return = progress.last_return;
    }
  }
  CHECK(rc == NASDQN_FAILED_PRECONDITION);
  CHECK(episodes_seen == 4);
  CHECK_OK(nasdqn_trainer_progress_get(trainer, &progress));
  CHECK(progress.episodes_done == 4 && progress.total_episodes == 4 && progress.finished == 1);
  CHECK(progress.total_steps == 120);
  CHECK(progress.arch_updates == 2);
  CHECK(progress.last_return <= 30.0f && progress.last_return > -31.0f);
  CHECK(progress.arch.layers >= 1 && progress.arch.layers <= 2);

  /* The trained network as a policy: Q-values equal the trainer's. */
  CHECK(nasdqn_trainer_policy_blob(trainer, NULL, 0, &need) == NASDQN_BUFFER_TOO_SMALL);
  CHECK(need <= sizeof g_blob);
  CHECK_OK(nasdqn_trainer_policy_blob(trainer, g_blob, sizeof g_blob, &written));
  CHECK(written == need);
  CHECK_OK(nasdqn_policy_blob_info(g_blob, written, NULL, &need));
  CHECK(need <= sizeof g_policy_storage);
  CHECK_OK(nasdqn_policy_init_blob(g_policy_storage, sizeof g_policy_storage, g_blob, written, &policy));
  if (policy == NULL) return;
  for (i = 0; i < 20; ++i) {
    const float angle = -3.0f + 0.3f * (float)i;
    const float obs[3] = {1.0f - 0.05f * (float)i, 0.1f * (float)(i % 7) - 0.3f, angle};
    float q_policy[3], q_trainer[3];
    uint32_t action = 99;
    CHECK_OK(nasdqn_policy_act(policy, obs, &action, q_policy));
    CHECK_OK(nasdqn_trainer_q_values(trainer, obs, q_trainer));
    for (j = 0; j < 3; ++j) CHECK(bits(q_policy[j]) == bits(q_trainer[j]));
    CHECK(action < 3);
    for (j = 0; j < 3; ++j) CHECK(!(q_trainer[j] > q_trainer[action]));
  }
  {
    nasdqn_eval_result a, b;
    CHECK_OK(nasdqn_policy_evaluate(policy, 1, 3, &a));
    CHECK_OK(nasdqn_policy_evaluate(policy, 1, 3, &b));
    CHECK(a.episodes == 3);
    CHECK(bits(a.mean) == bits(b.mean) && bits(a.std) == bits(b.std));
    CHECK(a.min <= a.mean && a.mean <= a.max);
    CHECK(nasdqn_policy_evaluate(policy, 1, 0, &a) == NASDQN_INVALID_ARGUMENT);
  }

  /* Deterministic: the same configuration again gives the same returns. */
  trainer = NULL;
  CHECK_OK(nasdqn_trainer_init(g_trainer_storage, sizeof g_trainer_storage, &config, &trainer));
  if (trainer == NULL) return;
  episodes_seen = 0;
  while (nasdqn_trainer_step(trainer, &ended) == NASDQN_OK) {
    if (ended && ++episodes_seen == 1) {
      CHECK_OK(nasdqn_trainer_progress_get(trainer, &progress));
      CHECK(bits(progress.last_return) == bits(first_return));
    }
  }
  CHECK(episodes_seen == 4);

  /* Fixed agent of the profile: its medium baseline. */
  CHECK_OK(nasdqn_trainer_config_mcu(&config, NASDQN_AGENT_FIXED));
  CHECK(config.layer_count == 1 && config.layers[0] == 2 && config.units[0] == 16 &&
        config.activations[0] == NASDQN_RELU);
  config.agent = 7;
  CHECK(nasdqn_trainer_config_check(&config, &message) == NASDQN_INVALID_ARGUMENT);
}

int main(void) {
  test_status_messages();
  test_flash_policy_and_blob();
  test_trainer_and_its_policy();
  printf("c_api: %d checks, %d failures\n", g_checks, g_failures);
  return g_failures == 0 ? 0 : 1;
}
