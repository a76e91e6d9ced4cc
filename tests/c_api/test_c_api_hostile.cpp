// Every function of the C interface (nasdqn/nasdqn.h) against a hostile
// caller: NULL for each pointer, storage too small at every size and at
// several alignments, sizes of SIZE_MAX, policy blobs truncated at every
// length and with a flipped byte at every offset, storage reused for a
// second init, garbage configurations and observations. Each call must
// return the status nasdqn.h documents for it, write nothing outside the
// memory it was given (canary bytes around every buffer) and, where the
// header says so, leave even that memory untouched. Buffers the library
// reads are exact-size heap copies, so the sanitizer build catches a read
// one byte too far.
#include <doctest/doctest.h>

#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "nasdqn/crc32.h"
#include "nasdqn/nasdqn.h"
#include "nasdqn/pendulum.h"
#include "nasdqn/policy.h"
#include "nasdqn/rng.h"

namespace {

constexpr unsigned char kCanary = 0xA5;
constexpr std::size_t kGuard = 64;
constexpr std::uint32_t kQuietNanBits = 0x7FC00000u;
const float kInf = std::numeric_limits<float>::infinity();

std::uint32_t bits(float x) {
  std::uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

float from_bits(std::uint32_t b) {
  float x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

// `size` bytes starting `offset` bytes past a 64-byte boundary, with canary
// bytes on both sides (and in the body until someone writes it).
class Guarded {
 public:
  Guarded(std::size_t size, std::size_t offset) : bytes_(kGuard + 64 + offset + size + kGuard, kCanary), size_(size) {
    const std::uintptr_t at = reinterpret_cast<std::uintptr_t>(bytes_.data()) + kGuard;
    const std::size_t pad = static_cast<std::size_t>((64u - at % 64u) % 64u);
    begin_ = kGuard + pad + offset;
  }
  unsigned char* data() { return bytes_.data() + begin_; }
  std::size_t size() const { return size_; }
  // No byte outside [data, data + size) changed.
  bool guards_intact() const {
    for (std::size_t k = 0; k < bytes_.size(); ++k) {
      if ((k < begin_ || k >= begin_ + size_) && bytes_[k] != kCanary) return false;
    }
    return true;
  }
  // No byte at all changed.
  bool untouched() const {
    for (unsigned char b : bytes_) {
      if (b != kCanary) return false;
    }
    return true;
  }

 private:
  std::vector<unsigned char> bytes_;
  std::size_t begin_ = 0;
  std::size_t size_;
};

// An exact-size heap copy of the first `n` bytes of `src` (n may exceed
// src's size: the rest is 0), so that a read past n is a heap overflow.
std::unique_ptr<std::uint8_t[]> exact_copy(const std::vector<std::uint8_t>& src, std::size_t n) {
  std::unique_ptr<std::uint8_t[]> out(new std::uint8_t[n == 0 ? 1 : n]);
  for (std::size_t k = 0; k < n; ++k) out[k] = k < src.size() ? src[k] : 0u;
  return out;
}

nasdqn_policy* const kStale = reinterpret_cast<nasdqn_policy*>(static_cast<std::uintptr_t>(0x1234));
nasdqn_trainer* const kStaleTrainer = reinterpret_cast<nasdqn_trainer*>(static_cast<std::uintptr_t>(0x1234));

nasdqn_arch arch_of(std::uint16_t layers, std::uint16_t units, std::uint8_t activation) {
  nasdqn_arch a;
  a.layers = layers;
  a.units = units;
  a.activation = activation;
  return a;
}

// Deterministic parameters, exact in float and not all equal.
std::vector<float> params_for(const nasdqn_arch& arch, int salt) {
  std::size_t n = 0;
  REQUIRE(nasdqn_param_count(&arch, &n) == NASDQN_OK);
  std::vector<float> p(n);
  for (std::size_t k = 0; k < n; ++k) {
    p[k] = static_cast<float>(static_cast<int>((k * 37u + static_cast<std::size_t>(salt) * 11u) % 17u) - 8) * 0.0625f;
  }
  return p;
}

// A flash policy in a storage vector of its own, and its blob.
struct PolicyFixture {
  nasdqn_arch arch;
  std::vector<float> params;
  std::vector<unsigned char> storage;
  nasdqn_policy* policy = nullptr;
  std::vector<std::uint8_t> blob;

  PolicyFixture(const nasdqn_arch& a, int salt) : arch(a), params(params_for(a, salt)) {
    std::size_t need = 0;
    REQUIRE(nasdqn_policy_flash_storage_bytes(&arch, &need) == NASDQN_OK);
    storage.assign(need, 0);
    REQUIRE(nasdqn_policy_init_flash(storage.data(), storage.size(), &arch, params.data(), params.size(), &policy) ==
            NASDQN_OK);
    std::size_t size = 0;
    REQUIRE(nasdqn_policy_to_blob(policy, nullptr, 0, &size) == NASDQN_BUFFER_TOO_SMALL);
    blob.assign(size, 0);
    std::size_t written = 0;
    REQUIRE(nasdqn_policy_to_blob(policy, blob.data(), blob.size(), &written) == NASDQN_OK);
    REQUIRE(written == size);
  }
};

// The Q-values of the C++ unchecked path over the same parameters: what a
// valid observation must get bit for bit.
void reference_q(const PolicyFixture& f, const float* obs, float* q, std::uint32_t* action) {
  nasdqn::ArchConfig a{f.arch.layers, f.arch.units, static_cast<nasdqn::Activation>(f.arch.activation)};
  std::vector<float> scratch(nasdqn::policy_scratch_bytes(a) / sizeof(float));
  nasdqn::Policy p;
  REQUIRE(nasdqn::policy_init(&p, a, f.params.data(), f.params.size(), scratch.data(), scratch.size() * 4).ok());
  *action = nasdqn::policy_q_values(p, obs, q);
}

// The status a blob with byte `offset` changed must get: the version field
// is read before the CRC, every other change is caught as corrupt (the
// magic, the frame checks or the CRC-32, which sees every one-byte change).
int flipped_byte_status(std::size_t offset) {
  return offset >= 8 && offset < 12 ? NASDQN_VERSION_MISMATCH : NASDQN_CORRUPT_DATA;
}

void store_u32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) b[at + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(v >> (8 * k));
}

void reseal(std::vector<std::uint8_t>& b) { store_u32(b, b.size() - 4, nasdqn::crc32(b.data(), b.size() - 4)); }

void check_refused_outputs(std::uint32_t action, const float* q) {
  CHECK(action == NASDQN_SAFE_ACTION);
  for (int k = 0; k < 3; ++k) CHECK(bits(q[k]) == kQuietNanBits);
}

// A trainer configuration small enough to init and finish many times.
nasdqn_trainer_config tiny_config() {
  nasdqn_trainer_config c;
  REQUIRE(nasdqn_trainer_config_mcu(&c, NASDQN_AGENT_NAS) == NASDQN_OK);
  c.seed = 3;
  c.total_episodes = 2;
  c.interval_episodes = 1;
  c.horizon = 12;
  c.replay_capacity = 64;
  c.batch_size = 8;
  c.learning_starts = 16;
  c.probe_states = 4;
  return c;
}

// A policy loaded from `blob` into *storage, sized by nasdqn_policy_blob_info.
nasdqn_policy* policy_of_blob(const std::vector<std::uint8_t>& blob, std::vector<unsigned char>* storage) {
  std::size_t need = 0;
  REQUIRE(nasdqn_policy_blob_info(blob.data(), blob.size(), nullptr, &need) == NASDQN_OK);
  storage->assign(need, 0);
  nasdqn_policy* policy = nullptr;
  REQUIRE(nasdqn_policy_init_blob(storage->data(), storage->size(), blob.data(), blob.size(), &policy) == NASDQN_OK);
  return policy;
}

// Trains to the end; the number of steps taken.
int train_to_end(nasdqn_trainer* t) {
  int steps = 0;
  while (nasdqn_trainer_step(t, nullptr) == NASDQN_OK) ++steps;
  return steps;
}

// The invalid observations of every class, each with one bad component.
std::vector<std::vector<float>> invalid_observations(float max_speed, float tolerance) {
  const float unit = 1.0f + tolerance;
  const float speed = max_speed + tolerance;
  std::vector<std::vector<float>> out;
  const float nonfinite[] = {std::numeric_limits<float>::quiet_NaN(), from_bits(0xFFC00000u), from_bits(0x7F800001u),
                             kInf, -kInf};
  for (int k = 0; k < 3; ++k) {
    for (float bad : nonfinite) {
      std::vector<float> o = {1.0f, 0.0f, 0.0f};
      o[static_cast<std::size_t>(k)] = bad;
      out.push_back(o);
    }
  }
  for (float w : {std::nextafter(speed, kInf), -std::nextafter(speed, kInf), 8.01f, -1e30f}) {
    out.push_back({1.0f, 0.0f, w});
  }
  for (float c : {std::nextafter(unit, kInf), -std::nextafter(unit, kInf), 1.01f, -1.01f, 3.0e38f}) {
    out.push_back({c, 0.0f, 0.0f});
    out.push_back({0.0f, c, 0.0f});
  }
  return out;
}

}  // namespace

TEST_CASE("nasdqn_status_message: a static non-empty text for every int, the ten codes distinct") {
  const int probes[] = {INT_MIN, -1000, -1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 100, INT_MAX};
  for (int code : probes) {
    const char* m = nasdqn_status_message(code);
    REQUIRE(m != nullptr);
    CHECK(std::strlen(m) > 1);
  }
  for (int a = NASDQN_OK; a <= NASDQN_DIVERGED; ++a) {
    for (int b = NASDQN_OK; b < a; ++b) CHECK(std::strcmp(nasdqn_status_message(a), nasdqn_status_message(b)) != 0);
  }
  CHECK(std::string(nasdqn_status_message(NASDQN_INVALID_OBSERVATION)).find("observation") != std::string::npos);
  CHECK(std::string(nasdqn_status_message(NASDQN_DIVERGED)).find("diverged") != std::string::npos);
  CHECK(std::string(nasdqn_status_message(NASDQN_DIVERGED + 1)).find("unknown") != std::string::npos);
  CHECK(std::string(nasdqn_status_message(-1)).find("unknown") != std::string::npos);
}

TEST_CASE("architecture queries: NULL and out-of-range shapes are refused and write nothing") {
  typedef int (*Query)(const nasdqn_arch*, size_t*);
  const Query queries[] = {nasdqn_param_count, nasdqn_policy_storage_bytes, nasdqn_policy_flash_storage_bytes};
  const nasdqn_arch bad[] = {arch_of(0, 2, 0), arch_of(9, 2, 0),  arch_of(1, 0, 0),   arch_of(1, 1025, 0),
                             arch_of(1, 2, 3), arch_of(1, 2, 255), arch_of(65535, 65535, 0)};
  const nasdqn_arch good = arch_of(1, 2, NASDQN_RELU);
  for (Query q : queries) {
    std::size_t out = 12345;
    CHECK(q(nullptr, &out) == NASDQN_INVALID_ARGUMENT);
    CHECK(out == 12345u);
    CHECK(q(&good, nullptr) == NASDQN_INVALID_ARGUMENT);
    CHECK(q(nullptr, nullptr) == NASDQN_INVALID_ARGUMENT);
    for (const nasdqn_arch& a : bad) {
      CHECK(q(&a, &out) == NASDQN_INVALID_ARGUMENT);
      CHECK(out == 12345u);
    }
  }
  // The largest shape: sizes that hold its parameters and scratch, no wrap.
  const nasdqn_arch big = arch_of(8, 1024, NASDQN_LEAKY_RELU);
  std::size_t count = 0, blob_storage = 0, flash_storage = 0;
  REQUIRE(nasdqn_param_count(&big, &count) == NASDQN_OK);
  REQUIRE(nasdqn_policy_storage_bytes(&big, &blob_storage) == NASDQN_OK);
  REQUIRE(nasdqn_policy_flash_storage_bytes(&big, &flash_storage) == NASDQN_OK);
  // mlp.h's layout: 3 x U + U, then (L - 1) x (U x U + U), then U x 3 + 3.
  CHECK(count == 4u * 1024u + 7u * (1024u * 1024u + 1024u) + 1024u * 3u + 3u);
  CHECK(flash_storage >= 2u * 1024u * sizeof(float));
  // The blob's storage is the flash storage plus a copy of the parameters.
  CHECK(blob_storage - flash_storage == count * sizeof(float));
}

TEST_CASE("blob_info and init_blob: every truncation and every flipped byte is refused, nothing written") {
  for (const nasdqn_arch& arch : {arch_of(1, 2, NASDQN_RELU), arch_of(2, 4, NASDQN_TANH)}) {
    CAPTURE(arch.layers);
    PolicyFixture f(arch, 1);
    const std::size_t size = f.blob.size();
    std::size_t need = 0;
    REQUIRE(nasdqn_policy_blob_info(f.blob.data(), size, nullptr, &need) == NASDQN_OK);
    Guarded storage(need, 1);

    // A refused blob: the code, no output written, storage untouched, *out NULL.
    auto check_refused = [&](const std::uint8_t* b, std::size_t n, int want) {
      nasdqn_arch got = arch_of(77, 77, 77);
      std::size_t bytes = 4321;
      CHECK(nasdqn_policy_blob_info(b, n, &got, &bytes) == want);
      CHECK(got.layers == 77);
      CHECK(bytes == 4321u);
      nasdqn_policy* out = kStale;
      CHECK(nasdqn_policy_init_blob(storage.data(), storage.size(), b, n, &out) == want);
      CHECK(out == nullptr);
      CHECK(storage.untouched());
      // Storage too small: the blob's fault is still the one reported.
      out = kStale;
      CHECK(nasdqn_policy_init_blob(storage.data(), 8, b, n, &out) == want);
      CHECK(out == nullptr);
    };

    for (std::size_t n = 0; n < size; ++n) {
      CAPTURE(n);
      const auto copy = exact_copy(f.blob, n);
      check_refused(copy.get(), n, NASDQN_CORRUPT_DATA);
    }
    {
      const auto longer = exact_copy(f.blob, size + 1);  // one trailing byte
      check_refused(longer.get(), size + 1, NASDQN_CORRUPT_DATA);
    }
    for (std::size_t at = 0; at < size; ++at) {
      for (unsigned mask : {0x01u, 0x80u, 0xFFu}) {
        CAPTURE(at);
        CAPTURE(mask);
        std::vector<std::uint8_t> damaged = f.blob;
        damaged[at] = static_cast<std::uint8_t>(damaged[at] ^ mask);
        const auto copy = exact_copy(damaged, size);
        check_refused(copy.get(), size, flipped_byte_status(at));
      }
    }
    // Damage with a correct CRC: a NaN parameter, a NaN bound of the
    // observation box, sizes that are not the plant's, another plant,
    // another version, a count that lies.
    const std::size_t params_at = nasdqn::kPolicyBlobHeaderBytes + 8u * 3u;  // after the pendulum's box
    std::vector<std::uint8_t> nan_param = f.blob;
    store_u32(nan_param, params_at, kQuietNanBits);
    reseal(nan_param);
    check_refused(nan_param.data(), size, NASDQN_NON_FINITE);
    std::vector<std::uint8_t> nan_bound = f.blob;
    store_u32(nan_bound, nasdqn::kPolicyBlobHeaderBytes, kQuietNanBits);
    reseal(nan_bound);
    check_refused(nan_bound.data(), size, NASDQN_CORRUPT_DATA);
    std::vector<std::uint8_t> sizes = f.blob;
    sizes[18] = 1;
    reseal(sizes);
    check_refused(sizes.data(), size, NASDQN_CORRUPT_DATA);
    std::vector<std::uint8_t> plant = f.blob;
    plant[17] = 1;  // cartpole, with the pendulum's sizes
    reseal(plant);
    check_refused(plant.data(), size, NASDQN_CORRUPT_DATA);
    plant[17] = 2;  // no such plant
    reseal(plant);
    check_refused(plant.data(), size, NASDQN_CORRUPT_DATA);
    for (const std::uint32_t other : {1u, 3u}) {
      std::vector<std::uint8_t> version = f.blob;
      store_u32(version, 8, other);
      reseal(version);
      check_refused(version.data(), size, NASDQN_VERSION_MISMATCH);
    }
    std::vector<std::uint8_t> count = f.blob;
    store_u32(count, 20, 0xFFFFFFFFu);
    reseal(count);
    check_refused(count.data(), size, NASDQN_CORRUPT_DATA);

    // The intact blob from an exact copy at odd addresses: accepted.
    for (std::size_t offset : {1u, 2u, 3u}) {
      Guarded at(size, offset);
      std::memcpy(at.data(), f.blob.data(), size);
      nasdqn_arch got;
      CHECK(nasdqn_policy_blob_info(at.data(), size, &got, nullptr) == NASDQN_OK);
      CHECK((got.layers == arch.layers && got.units == arch.units && got.activation == arch.activation));
      CHECK(nasdqn_policy_blob_info(at.data(), size, nullptr, nullptr) == NASDQN_OK);
    }
  }
}

TEST_CASE("blob sizes up to SIZE_MAX: refused after reading the 24-byte header only") {
  PolicyFixture f(arch_of(1, 2, NASDQN_RELU), 2);
  // Only the header exists; a read past it is a heap overflow.
  const auto header = exact_copy(f.blob, nasdqn::kPolicyBlobHeaderBytes);
  std::vector<std::uint8_t> huge_header(f.blob.begin(), f.blob.begin() + nasdqn::kPolicyBlobHeaderBytes);
  // 8 x 1024 units, leaky ReLU, with the parameter count that shape has.
  const nasdqn_arch big = arch_of(8, 1024, NASDQN_LEAKY_RELU);
  std::size_t big_count = 0;
  REQUIRE(nasdqn_param_count(&big, &big_count) == NASDQN_OK);
  huge_header[12] = 8;
  huge_header[13] = 0;
  huge_header[14] = 0;
  huge_header[15] = 4;
  huge_header[16] = NASDQN_LEAKY_RELU;
  store_u32(huge_header, 20, static_cast<std::uint32_t>(big_count));
  const auto big_header = exact_copy(huge_header, huge_header.size());
  Guarded storage(4096, 0);
  const std::size_t sizes[] = {SIZE_MAX, SIZE_MAX - 1, SIZE_MAX - 27, SIZE_MAX / 2, f.blob.size() + 1, 28};
  for (const std::uint8_t* b : {header.get(), big_header.get()}) {
    for (std::size_t n : sizes) {
      CAPTURE(n);
      std::size_t bytes = 99;
      CHECK(nasdqn_policy_blob_info(b, n, nullptr, &bytes) == NASDQN_CORRUPT_DATA);
      CHECK(bytes == 99u);
      nasdqn_policy* out = kStale;
      CHECK(nasdqn_policy_init_blob(storage.data(), storage.size(), b, n, &out) == NASDQN_CORRUPT_DATA);
      CHECK(out == nullptr);
      CHECK(nasdqn_policy_init_blob(storage.data(), SIZE_MAX, b, n, &out) == NASDQN_CORRUPT_DATA);
      CHECK(storage.untouched());
    }
  }
}

TEST_CASE("init_blob: NULL arguments, every storage size at several alignments, SIZE_MAX, reuse") {
  PolicyFixture f(arch_of(1, 2, NASDQN_RELU), 3);
  PolicyFixture g(arch_of(1, 2, NASDQN_RELU), 4);
  const std::size_t size = f.blob.size();
  const auto blob = exact_copy(f.blob, size);
  std::size_t need = 0;
  REQUIRE(nasdqn_policy_blob_info(blob.get(), size, nullptr, &need) == NASDQN_OK);
  {
    Guarded storage(need, 0);
    nasdqn_policy* out = kStale;
    CHECK(nasdqn_policy_init_blob(nullptr, need, blob.get(), size, &out) == NASDQN_INVALID_ARGUMENT);
    CHECK(out == nullptr);
    out = kStale;
    CHECK(nasdqn_policy_init_blob(storage.data(), need, nullptr, size, &out) == NASDQN_INVALID_ARGUMENT);
    CHECK(out == nullptr);
    CHECK(nasdqn_policy_init_blob(storage.data(), need, blob.get(), size, nullptr) == NASDQN_INVALID_ARGUMENT);
    CHECK(nasdqn_policy_blob_info(nullptr, size, nullptr, nullptr) == NASDQN_INVALID_ARGUMENT);
    CHECK(nasdqn_policy_blob_info(nullptr, 0, nullptr, nullptr) == NASDQN_INVALID_ARGUMENT);
    CHECK(storage.untouched());
  }
  const float obs[3] = {0.6f, -0.8f, 2.5f};
  float want_q[3];
  std::uint32_t want_action = 0;
  reference_q(f, obs, want_q, &want_action);

  for (std::size_t offset : {0u, 1u, 2u, 3u, 8u, 33u, 63u}) {
    CAPTURE(offset);
    // Every size from 0 up: refused (untouched, *out NULL) until the first
    // that fits, accepted from there, writing only inside what it was given.
    std::size_t first_fit = 0;
    for (std::size_t n = 0; n <= need; ++n) {
      Guarded storage(n, offset);
      nasdqn_policy* out = kStale;
      const int rc = nasdqn_policy_init_blob(storage.data(), n, blob.get(), size, &out);
      if (first_fit == 0 && rc == NASDQN_OK) first_fit = n;
      if (first_fit == 0) {
        CAPTURE(n);
        CHECK(rc == NASDQN_BUFFER_TOO_SMALL);
        CHECK(out == nullptr);
        CHECK(storage.untouched());
        continue;
      }
      REQUIRE(rc == NASDQN_OK);
      REQUIRE(out != nullptr);
      std::uint32_t action = 9;
      float q[3];
      CHECK(nasdqn_policy_act(out, obs, &action, q) == NASDQN_OK);
      CHECK(action == want_action);
      for (int j = 0; j < 3; ++j) CHECK(bits(q[j]) == bits(want_q[j]));
      CHECK(storage.guards_intact());
    }
    CHECK(first_fit > 0);
    CHECK(first_fit <= need);
    // A storage size that overstates: only the bytes it needs are written.
    Guarded exact(first_fit, offset);
    nasdqn_policy* out = nullptr;
    REQUIRE(nasdqn_policy_init_blob(exact.data(), SIZE_MAX, blob.get(), size, &out) == NASDQN_OK);
    std::uint32_t action = 9;
    CHECK(nasdqn_policy_act(out, obs, &action, nullptr) == NASDQN_OK);
    CHECK(action == want_action);
    CHECK(exact.guards_intact());
    // Reused for a second init: the new network answers.
    nasdqn_policy* second = nullptr;
    REQUIRE(nasdqn_policy_init_blob(exact.data(), first_fit, g.blob.data(), g.blob.size(), &second) == NASDQN_OK);
    float q[3], g_q[3];
    std::uint32_t g_action = 0;
    reference_q(g, obs, g_q, &g_action);
    CHECK(nasdqn_policy_act(second, obs, &action, q) == NASDQN_OK);
    CHECK(action == g_action);
    for (int j = 0; j < 3; ++j) CHECK(bits(q[j]) == bits(g_q[j]));
    CHECK(exact.guards_intact());
  }
}

TEST_CASE("init_flash: NULL arguments, misaligned or miscounted parameters, every storage size, reuse") {
  const nasdqn_arch arch = arch_of(1, 2, NASDQN_RELU);
  PolicyFixture f(arch, 5);
  const std::vector<float> params = f.params;
  std::size_t need = 0;
  REQUIRE(nasdqn_policy_flash_storage_bytes(&arch, &need) == NASDQN_OK);
  Guarded storage(need, 1);
  auto refused = [&](void* s, std::size_t bytes, const nasdqn_arch* a, const float* p, std::size_t n, int want) {
    nasdqn_policy* out = kStale;
    CHECK(nasdqn_policy_init_flash(s, bytes, a, p, n, &out) == want);
    CHECK(out == nullptr);
    CHECK(storage.untouched());
  };
  refused(nullptr, need, &arch, params.data(), params.size(), NASDQN_INVALID_ARGUMENT);
  refused(storage.data(), need, nullptr, params.data(), params.size(), NASDQN_INVALID_ARGUMENT);
  refused(storage.data(), need, &arch, nullptr, params.size(), NASDQN_INVALID_ARGUMENT);
  CHECK(nasdqn_policy_init_flash(storage.data(), need, &arch, params.data(), params.size(), nullptr) ==
        NASDQN_INVALID_ARGUMENT);
  const nasdqn_arch bad_arch = arch_of(1, 2, 9);
  refused(storage.data(), need, &bad_arch, params.data(), params.size(), NASDQN_INVALID_ARGUMENT);
  for (std::size_t n : {std::size_t{0}, params.size() - 1, params.size() + 1, SIZE_MAX, SIZE_MAX / 4 + 1}) {
    CAPTURE(n);
    refused(storage.data(), need, &arch, params.data(), n, NASDQN_INVALID_ARGUMENT);
  }
  // Parameters at an address 1 or 2 bytes past float alignment.
  for (std::size_t offset : {1u, 2u, 3u}) {
    Guarded misaligned(params.size() * sizeof(float), offset);
    std::memcpy(misaligned.data(), params.data(), params.size() * sizeof(float));
    refused(storage.data(), need, &arch, reinterpret_cast<const float*>(misaligned.data()), params.size(),
            NASDQN_INVALID_ARGUMENT);
  }
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), kInf, -kInf}) {
    std::vector<float> p = params;
    p[p.size() / 2] = bad;
    refused(storage.data(), need, &arch, p.data(), p.size(), NASDQN_NON_FINITE);
  }

  const float obs[3] = {-0.28f, 0.96f, -7.5f};
  float want_q[3];
  std::uint32_t want_action = 0;
  reference_q(f, obs, want_q, &want_action);
  for (std::size_t offset : {0u, 1u, 2u, 5u, 63u}) {
    CAPTURE(offset);
    std::size_t first_fit = 0;
    for (std::size_t n = 0; n <= need; ++n) {
      Guarded s(n, offset);
      nasdqn_policy* out = kStale;
      const int rc = nasdqn_policy_init_flash(s.data(), n, &arch, params.data(), params.size(), &out);
      if (first_fit == 0 && rc == NASDQN_OK) first_fit = n;
      if (first_fit == 0) {
        CAPTURE(n);
        CHECK(rc == NASDQN_BUFFER_TOO_SMALL);
        CHECK(out == nullptr);
        CHECK(s.untouched());
        continue;
      }
      REQUIRE(rc == NASDQN_OK);
      std::uint32_t action = 9;
      float q[3];
      CHECK(nasdqn_policy_act(out, obs, &action, q) == NASDQN_OK);
      CHECK(action == want_action);
      for (int j = 0; j < 3; ++j) CHECK(bits(q[j]) == bits(want_q[j]));
      CHECK(s.guards_intact());
    }
    CHECK(first_fit > 0);
    CHECK(first_fit <= need);
    Guarded exact(first_fit, offset);
    nasdqn_policy* out = nullptr;
    REQUIRE(nasdqn_policy_init_flash(exact.data(), SIZE_MAX, &arch, params.data(), params.size(), &out) == NASDQN_OK);
    std::uint32_t action = 9;
    CHECK(nasdqn_policy_act(out, obs, &action, nullptr) == NASDQN_OK);
    CHECK(exact.guards_intact());
    // Reused: a second flash init over other parameters.
    PolicyFixture g(arch, 6);
    nasdqn_policy* second = nullptr;
    REQUIRE(nasdqn_policy_init_flash(exact.data(), first_fit, &arch, g.params.data(), g.params.size(), &second) ==
            NASDQN_OK);
    float q[3], g_q[3];
    std::uint32_t g_action = 0;
    reference_q(g, obs, g_q, &g_action);
    CHECK(nasdqn_policy_act(second, obs, &action, q) == NASDQN_OK);
    for (int j = 0; j < 3; ++j) CHECK(bits(q[j]) == bits(g_q[j]));
    CHECK(exact.guards_intact());
  }
  // The parameters are only read.
  for (std::size_t k = 0; k < params.size(); ++k) CHECK(bits(params[k]) == bits(f.params[k]));
}

TEST_CASE("policy_act: NULL arguments and every class of invalid observation give the safe action, NaN Q") {
  PolicyFixture f(arch_of(2, 4, NASDQN_LEAKY_RELU), 7);
  const float ok_obs[3] = {1.0f, 0.0f, 0.0f};
  std::uint32_t action = 77;
  float q[3] = {1.0f, 2.0f, 3.0f};
  CHECK(nasdqn_policy_act(nullptr, ok_obs, &action, q) == NASDQN_INVALID_ARGUMENT);
  check_refused_outputs(action, q);
  action = 77;
  q[0] = q[1] = q[2] = 1.0f;
  CHECK(nasdqn_policy_act(f.policy, nullptr, &action, q) == NASDQN_INVALID_ARGUMENT);
  check_refused_outputs(action, q);
  q[0] = q[1] = q[2] = 1.0f;
  CHECK(nasdqn_policy_act(f.policy, ok_obs, nullptr, q) == NASDQN_INVALID_ARGUMENT);
  CHECK(bits(q[1]) == kQuietNanBits);
  CHECK(nasdqn_policy_act(nullptr, nullptr, nullptr, nullptr) == NASDQN_INVALID_ARGUMENT);

  float max_speed = 0.0f, tolerance = 0.0f;
  REQUIRE(nasdqn_policy_observation_limits(f.policy, &max_speed, &tolerance) == NASDQN_OK);
  CHECK(max_speed == 8.0f);
  CHECK(tolerance == nasdqn::kObservationTolerance);
  for (const std::vector<float>& o : invalid_observations(max_speed, tolerance)) {
    CAPTURE(o[0]);
    CAPTURE(o[1]);
    CAPTURE(o[2]);
    // Observation and Q-values inside guards: nothing written around them.
    Guarded obs(3 * sizeof(float), 0), q_out(3 * sizeof(float), 0);
    std::memcpy(obs.data(), o.data(), 3 * sizeof(float));
    action = 77;
    CHECK(nasdqn_policy_act(f.policy, reinterpret_cast<const float*>(obs.data()), &action,
                            reinterpret_cast<float*>(q_out.data())) == NASDQN_INVALID_OBSERVATION);
    float got[3];
    std::memcpy(got, q_out.data(), sizeof got);
    check_refused_outputs(action, got);
    CHECK(q_out.guards_intact());
    action = 77;
    CHECK(nasdqn_policy_act(f.policy, o.data(), &action, nullptr) == NASDQN_INVALID_OBSERVATION);
    CHECK(action == NASDQN_SAFE_ACTION);
  }
  // The bounds themselves are valid, with the unchecked path's bits.
  const float unit = 1.0f + tolerance, speed = max_speed + tolerance;
  const float edges[][3] = {{unit, -unit, speed}, {-unit, unit, -speed}, {0.0f, 0.0f, 0.0f}, {-1.0f, 0.0f, 8.0f}};
  for (const auto& o : edges) {
    float want[3];
    std::uint32_t want_action = 0;
    reference_q(f, o, want, &want_action);
    CHECK(nasdqn_policy_act(f.policy, o, &action, q) == NASDQN_OK);
    CHECK(action == want_action);
    for (int j = 0; j < 3; ++j) CHECK(bits(q[j]) == bits(want[j]));
  }
}

TEST_CASE("observation limits through C: NULL, invalid values keep the old limits, new limits move the bounds") {
  PolicyFixture f(arch_of(1, 2, NASDQN_RELU), 8);
  float max_speed = 1.0f, tolerance = 1.0f;
  CHECK(nasdqn_policy_set_observation_limits(nullptr, 8.0f, 1e-3f) == NASDQN_INVALID_ARGUMENT);
  CHECK(nasdqn_policy_observation_limits(nullptr, &max_speed, &tolerance) == NASDQN_INVALID_ARGUMENT);
  CHECK(nasdqn_policy_observation_limits(f.policy, nullptr, &tolerance) == NASDQN_INVALID_ARGUMENT);
  CHECK(nasdqn_policy_observation_limits(f.policy, &max_speed, nullptr) == NASDQN_INVALID_ARGUMENT);
  CHECK(max_speed == 1.0f);
  CHECK(tolerance == 1.0f);
  struct Case {
    float max_speed, tolerance;
    int want;
  };
  const Case bad[] = {
      {0.0f, 1e-3f, NASDQN_INVALID_ARGUMENT},   {-1.0f, 1e-3f, NASDQN_INVALID_ARGUMENT},
      {8.0f, 0.0f, NASDQN_INVALID_ARGUMENT},    {8.0f, -0.0f, NASDQN_INVALID_ARGUMENT},
      {NAN, 1e-3f, NASDQN_NON_FINITE},          {8.0f, NAN, NASDQN_NON_FINITE},
      {kInf, 1e-3f, NASDQN_NON_FINITE},         {8.0f, -kInf, NASDQN_NON_FINITE},
      {FLT_MAX, FLT_MAX, NASDQN_NON_FINITE},
  };
  for (const Case& c : bad) {
    CAPTURE(c.max_speed);
    CAPTURE(c.tolerance);
    CHECK(nasdqn_policy_set_observation_limits(f.policy, c.max_speed, c.tolerance) == c.want);
    REQUIRE(nasdqn_policy_observation_limits(f.policy, &max_speed, &tolerance) == NASDQN_OK);
    CHECK(max_speed == 8.0f);
    CHECK(tolerance == nasdqn::kObservationTolerance);
  }
  REQUIRE(nasdqn_policy_set_observation_limits(f.policy, 12.0f, 0.125f) == NASDQN_OK);
  REQUIRE(nasdqn_policy_observation_limits(f.policy, &max_speed, &tolerance) == NASDQN_OK);
  CHECK(max_speed == 12.0f);
  CHECK(tolerance == 0.125f);
  std::uint32_t action = 0;
  const float fast[3] = {1.125f, 0.0f, 12.125f};
  CHECK(nasdqn_policy_act(f.policy, fast, &action, nullptr) == NASDQN_OK);
  const float faster[3] = {1.0f, 0.0f, std::nextafter(12.125f, kInf)};
  CHECK(nasdqn_policy_act(f.policy, faster, &action, nullptr) == NASDQN_INVALID_OBSERVATION);
  CHECK(action == NASDQN_SAFE_ACTION);
  // A re-init restores the paper pendulum's limits.
  nasdqn_policy* again = nullptr;
  REQUIRE(nasdqn_policy_init_flash(f.storage.data(), f.storage.size(), &f.arch, f.params.data(), f.params.size(),
                                   &again) == NASDQN_OK);
  REQUIRE(nasdqn_policy_observation_limits(again, &max_speed, &tolerance) == NASDQN_OK);
  CHECK(max_speed == 8.0f);
  CHECK(nasdqn_policy_act(again, fast, &action, nullptr) == NASDQN_INVALID_OBSERVATION);
}

TEST_CASE("policy_arch and policy_to_blob: NULL, every capacity, SIZE_MAX capacity") {
  PolicyFixture f(arch_of(2, 4, NASDQN_RELU), 9);
  nasdqn_arch got = arch_of(7, 7, 7);
  CHECK(nasdqn_policy_arch(nullptr, &got) == NASDQN_INVALID_ARGUMENT);
  CHECK(got.layers == 7);
  CHECK(nasdqn_policy_arch(f.policy, nullptr) == NASDQN_INVALID_ARGUMENT);
  CHECK(nasdqn_policy_arch(f.policy, &got) == NASDQN_OK);
  CHECK((got.layers == 2 && got.units == 4 && got.activation == NASDQN_RELU));

  const std::size_t need = f.blob.size();
  std::size_t written = 5;
  Guarded one(need, 0);
  CHECK(nasdqn_policy_to_blob(nullptr, one.data(), need, &written) == NASDQN_INVALID_ARGUMENT);
  CHECK(written == 5u);
  CHECK(nasdqn_policy_to_blob(f.policy, one.data(), need, nullptr) == NASDQN_INVALID_ARGUMENT);
  CHECK(one.untouched());
  CHECK(nasdqn_policy_to_blob(f.policy, nullptr, SIZE_MAX, &written) == NASDQN_BUFFER_TOO_SMALL);
  CHECK(written == need);
  for (std::size_t cap = 0; cap < need; ++cap) {
    Guarded out(cap, 1);
    written = 0;
    CHECK(nasdqn_policy_to_blob(f.policy, out.data(), cap, &written) == NASDQN_BUFFER_TOO_SMALL);
    CHECK(written == need);
    CHECK(out.untouched());
  }
  for (std::size_t capacity : {need, SIZE_MAX}) {
    Guarded out(need, 3);
    written = 0;
    CHECK(nasdqn_policy_to_blob(f.policy, out.data(), capacity, &written) == NASDQN_OK);
    CHECK(written == need);
    CHECK(out.guards_intact());
    CHECK(std::memcmp(out.data(), f.blob.data(), need) == 0);
  }
}

TEST_CASE("policy_evaluate: NULL and zero episodes are refused and write nothing") {
  PolicyFixture f(arch_of(1, 2, NASDQN_RELU), 10);
  nasdqn_eval_result r;
  std::memset(&r, 0xA5, sizeof r);
  nasdqn_eval_result before = r;
  CHECK(nasdqn_policy_evaluate(nullptr, 1, 1, &r) == NASDQN_INVALID_ARGUMENT);
  CHECK(nasdqn_policy_evaluate(f.policy, 1, 1, nullptr) == NASDQN_INVALID_ARGUMENT);
  CHECK(nasdqn_policy_evaluate(f.policy, 1, 0, &r) == NASDQN_INVALID_ARGUMENT);
  CHECK(std::memcmp(&r, &before, sizeof r) == 0);
  CHECK(nasdqn_policy_evaluate(f.policy, UINT64_MAX, 1, &r) == NASDQN_OK);
  CHECK(r.episodes == 1u);
  CHECK(r.min == r.max);
}

TEST_CASE("trainer presets and config_check: NULL, unknown agents, hostile counts and values") {
  nasdqn_trainer_config c;
  std::memset(&c, 0xA5, sizeof c);
  const nasdqn_trainer_config before = c;
  for (std::uint32_t agent : {4u, 5u, 1000u, 0xFFFFFFFFu}) {
    CHECK(nasdqn_trainer_config_paper(&c, agent) == NASDQN_INVALID_ARGUMENT);
    CHECK(nasdqn_trainer_config_mcu(&c, agent) == NASDQN_INVALID_ARGUMENT);
    CHECK(std::memcmp(&c, &before, sizeof c) == 0);
  }
  CHECK(nasdqn_trainer_config_paper(nullptr, NASDQN_AGENT_NAS) == NASDQN_INVALID_ARGUMENT);
  CHECK(nasdqn_trainer_config_mcu(nullptr, NASDQN_AGENT_NAS) == NASDQN_INVALID_ARGUMENT);
  const char* message = nullptr;
  CHECK(nasdqn_trainer_config_check(nullptr, &message) == NASDQN_INVALID_ARGUMENT);
  REQUIRE(message != nullptr);
  CHECK(std::strlen(message) > 3);
  CHECK(nasdqn_trainer_config_check(nullptr, nullptr) == NASDQN_INVALID_ARGUMENT);
  std::size_t bytes = 77;
  CHECK(nasdqn_trainer_storage_bytes(nullptr, &bytes) == NASDQN_INVALID_ARGUMENT);
  CHECK(bytes == 77u);
  const nasdqn_trainer_config good = tiny_config();
  CHECK(nasdqn_trainer_storage_bytes(&good, nullptr) == NASDQN_INVALID_ARGUMENT);
  CHECK(nasdqn_trainer_config_check(&good, nullptr) == NASDQN_OK);
  REQUIRE(nasdqn_trainer_storage_bytes(&good, &bytes) == NASDQN_OK);

  // One field broken at a time; check, storage_bytes and init all refuse it
  // with the same code, and init writes nothing.
  struct Bad {
    const char* what;
    void (*edit)(nasdqn_trainer_config&);
    int want;
  };
  const Bad bad[] = {
      {"agent", [](nasdqn_trainer_config& x) { x.agent = 99; }, NASDQN_INVALID_ARGUMENT},
      {"layer_count 0", [](nasdqn_trainer_config& x) { x.layer_count = 0; }, NASDQN_INVALID_ARGUMENT},
      {"layer_count 9", [](nasdqn_trainer_config& x) { x.layer_count = 9; }, NASDQN_INVALID_ARGUMENT},
      {"layer_count max", [](nasdqn_trainer_config& x) { x.layer_count = 0xFFFFFFFFu; }, NASDQN_INVALID_ARGUMENT},
      {"unit_count max", [](nasdqn_trainer_config& x) { x.unit_count = 0xFFFFFFFFu; }, NASDQN_INVALID_ARGUMENT},
      {"activation_count 4", [](nasdqn_trainer_config& x) { x.activation_count = 4; }, NASDQN_INVALID_ARGUMENT},
      {"activation_count max", [](nasdqn_trainer_config& x) { x.activation_count = 0xFFFFFFFFu; },
       NASDQN_INVALID_ARGUMENT},
      {"activation 3", [](nasdqn_trainer_config& x) { x.activations[0] = 3; }, NASDQN_INVALID_ARGUMENT},
      {"activation 255", [](nasdqn_trainer_config& x) { x.activations[0] = 255; }, NASDQN_INVALID_ARGUMENT},
      {"layers 0", [](nasdqn_trainer_config& x) { x.layers[0] = 0; }, NASDQN_INVALID_ARGUMENT},
      {"layers 65535", [](nasdqn_trainer_config& x) { x.layers[0] = 65535; }, NASDQN_INVALID_ARGUMENT},
      {"units 1025", [](nasdqn_trainer_config& x) { x.units[0] = 1025; }, NASDQN_INVALID_ARGUMENT},
      {"duplicate", [](nasdqn_trainer_config& x) { x.layers[1] = x.layers[0]; }, NASDQN_INVALID_ARGUMENT},
      {"192 configurations",
       [](nasdqn_trainer_config& x) {
         x.layer_count = 8;
         x.unit_count = 8;
         x.activation_count = 3;
         for (std::uint16_t k = 0; k < 8; ++k) {
           x.layers[k] = static_cast<std::uint16_t>(1 + k);
           x.units[k] = static_cast<std::uint16_t>(1 + k);
         }
         for (std::uint8_t k = 0; k < 3; ++k) x.activations[k] = k;
       },
       NASDQN_CAPACITY_EXCEEDED},
      {"total_episodes 0", [](nasdqn_trainer_config& x) { x.total_episodes = 0; }, NASDQN_INVALID_ARGUMENT},
      {"interval 0", [](nasdqn_trainer_config& x) { x.interval_episodes = 0; }, NASDQN_INVALID_ARGUMENT},
      {"horizon 0", [](nasdqn_trainer_config& x) { x.horizon = 0; }, NASDQN_INVALID_ARGUMENT},
      {"replay 0", [](nasdqn_trainer_config& x) { x.replay_capacity = 0; }, NASDQN_INVALID_ARGUMENT},
      {"replay 2^24 + 1", [](nasdqn_trainer_config& x) { x.replay_capacity = (1u << 24) + 1u; },
       NASDQN_INVALID_ARGUMENT},
      {"replay max", [](nasdqn_trainer_config& x) { x.replay_capacity = 0xFFFFFFFFu; }, NASDQN_INVALID_ARGUMENT},
      {"batch 0", [](nasdqn_trainer_config& x) { x.batch_size = 0; }, NASDQN_INVALID_ARGUMENT},
      {"batch 4097", [](nasdqn_trainer_config& x) { x.batch_size = 4097; }, NASDQN_INVALID_ARGUMENT},
      {"learning_starts", [](nasdqn_trainer_config& x) { x.learning_starts = x.replay_capacity + 1; },
       NASDQN_INVALID_ARGUMENT},
      {"probes 0", [](nasdqn_trainer_config& x) { x.probe_states = 0; }, NASDQN_INVALID_ARGUMENT},
      {"probes 1025", [](nasdqn_trainer_config& x) { x.probe_states = 1025; }, NASDQN_INVALID_ARGUMENT},
      {"grow ladder 0",
       [](nasdqn_trainer_config& x) {
         REQUIRE(nasdqn_trainer_config_mcu(&x, NASDQN_AGENT_GROW) == NASDQN_OK);
         x.ladder_count = 0;
       },
       NASDQN_INVALID_ARGUMENT},
      {"grow ladder max",
       [](nasdqn_trainer_config& x) {
         REQUIRE(nasdqn_trainer_config_mcu(&x, NASDQN_AGENT_GROW) == NASDQN_OK);
         x.ladder_count = 0xFFFFFFFFu;
       },
       NASDQN_INVALID_ARGUMENT},
      {"grow rung activation",
       [](nasdqn_trainer_config& x) {
         REQUIRE(nasdqn_trainer_config_mcu(&x, NASDQN_AGENT_GROW) == NASDQN_OK);
         x.ladder[1].activation = 200;
       },
       NASDQN_INVALID_ARGUMENT},
      {"grow rung units",
       [](nasdqn_trainer_config& x) {
         REQUIRE(nasdqn_trainer_config_mcu(&x, NASDQN_AGENT_GROW) == NASDQN_OK);
         x.ladder[0].units = 0;
       },
       NASDQN_INVALID_ARGUMENT},
      {"grow plateau NaN",
       [](nasdqn_trainer_config& x) {
         REQUIRE(nasdqn_trainer_config_mcu(&x, NASDQN_AGENT_GROW) == NASDQN_OK);
         x.grow_plateau_tolerance = NAN;
       },
       NASDQN_NON_FINITE},
      {"deploy Inf",
       [](nasdqn_trainer_config& x) {
         REQUIRE(nasdqn_trainer_config_mcu(&x, NASDQN_AGENT_GROW) == NASDQN_OK);
         x.deploy_smallest_within = kInf;
       },
       NASDQN_NON_FINITE},
  };
  for (const Bad& b : bad) {
    CAPTURE(b.what);
    nasdqn_trainer_config x = tiny_config();
    b.edit(x);
    message = nullptr;
    CHECK(nasdqn_trainer_config_check(&x, &message) == b.want);
    REQUIRE(message != nullptr);
    CHECK(std::string(message) != "ok");
    std::size_t n = 77;
    CHECK(nasdqn_trainer_storage_bytes(&x, &n) == b.want);
    CHECK(n == 77u);
    Guarded storage(bytes, 0);
    nasdqn_trainer* out = kStaleTrainer;
    CHECK(nasdqn_trainer_init(storage.data(), storage.size(), &x, &out) == b.want);
    CHECK(out == nullptr);
    CHECK(storage.untouched());
  }
}

TEST_CASE("trainer_init: NULL arguments, undersized storage at several alignments, SIZE_MAX, reuse") {
  const nasdqn_trainer_config c = tiny_config();
  std::size_t need = 0;
  REQUIRE(nasdqn_trainer_storage_bytes(&c, &need) == NASDQN_OK);
  {
    Guarded storage(need, 0);
    nasdqn_trainer* out = kStaleTrainer;
    CHECK(nasdqn_trainer_init(nullptr, need, &c, &out) == NASDQN_INVALID_ARGUMENT);
    CHECK(out == nullptr);
    out = kStaleTrainer;
    CHECK(nasdqn_trainer_init(storage.data(), need, nullptr, &out) == NASDQN_INVALID_ARGUMENT);
    CHECK(out == nullptr);
    CHECK(nasdqn_trainer_init(storage.data(), need, &c, nullptr) == NASDQN_INVALID_ARGUMENT);
    CHECK(storage.untouched());
  }
  float first_return = 0.0f;
  bool have_first = false;
  for (std::size_t offset : {0u, 1u, 2u, 63u}) {
    CAPTURE(offset);
    // The smallest size that fits, by bisection (a refusal is cheap: it
    // happens before anything is written).
    std::size_t lo = 0, hi = need;
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      Guarded probe(mid, offset);
      nasdqn_trainer* out = kStaleTrainer;
      const int rc = nasdqn_trainer_init(probe.data(), mid, &c, &out);
      if (rc == NASDQN_OK) {
        hi = mid;
      } else {
        CHECK(rc == NASDQN_BUFFER_TOO_SMALL);
        CHECK(out == nullptr);
        CHECK(probe.untouched());
        lo = mid + 1;
      }
    }
    const std::size_t first_fit = lo;
    CHECK(first_fit <= need);
    CHECK(first_fit + 63u >= need);  // the padding is the only slack
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, first_fit - 64u, first_fit - 1u}) {
      Guarded small(n, offset);
      nasdqn_trainer* out = kStaleTrainer;
      CHECK(nasdqn_trainer_init(small.data(), n, &c, &out) == NASDQN_BUFFER_TOO_SMALL);
      CHECK(out == nullptr);
      CHECK(small.untouched());
    }
    // At the smallest size, and with SIZE_MAX over the same bytes: a whole
    // run writes only inside the storage.
    for (std::size_t claimed : {first_fit, SIZE_MAX}) {
      Guarded storage(first_fit, offset);
      nasdqn_trainer* t = nullptr;
      REQUIRE(nasdqn_trainer_init(storage.data(), claimed, &c, &t) == NASDQN_OK);
      REQUIRE(t != nullptr);
      CHECK(train_to_end(t) == 24);
      nasdqn_trainer_progress p;
      REQUIRE(nasdqn_trainer_progress_get(t, &p) == NASDQN_OK);
      CHECK(p.finished == 1);
      if (!have_first) {
        first_return = p.last_return;
        have_first = true;
      }
      CHECK(bits(p.last_return) == bits(first_return));
      CHECK(storage.guards_intact());
      // Reused for a second init: starts over and trains the same run.
      nasdqn_trainer* again = nullptr;
      REQUIRE(nasdqn_trainer_init(storage.data(), first_fit, &c, &again) == NASDQN_OK);
      REQUIRE(nasdqn_trainer_progress_get(again, &p) == NASDQN_OK);
      CHECK(p.episodes_done == 0u);
      CHECK(p.total_steps == 0u);
      CHECK(train_to_end(again) == 24);
      REQUIRE(nasdqn_trainer_progress_get(again, &p) == NASDQN_OK);
      CHECK(bits(p.last_return) == bits(first_return));
      CHECK(storage.guards_intact());
    }
  }
}

TEST_CASE("trainer step, progress, q_values and policy_blob: NULL, after the end, invalid observations") {
  const nasdqn_trainer_config c = tiny_config();
  std::size_t need = 0;
  REQUIRE(nasdqn_trainer_storage_bytes(&c, &need) == NASDQN_OK);
  std::vector<unsigned char> storage(need);
  nasdqn_trainer* t = nullptr;
  REQUIRE(nasdqn_trainer_init(storage.data(), storage.size(), &c, &t) == NASDQN_OK);

  int ended = 1;
  CHECK(nasdqn_trainer_step(nullptr, &ended) == NASDQN_INVALID_ARGUMENT);
  CHECK(ended == 0);
  CHECK(nasdqn_trainer_step(nullptr, nullptr) == NASDQN_INVALID_ARGUMENT);
  nasdqn_trainer_progress p;
  std::memset(&p, 0xA5, sizeof p);
  const nasdqn_trainer_progress before = p;
  CHECK(nasdqn_trainer_progress_get(nullptr, &p) == NASDQN_INVALID_ARGUMENT);
  CHECK(std::memcmp(&p, &before, sizeof p) == 0);
  CHECK(nasdqn_trainer_progress_get(t, nullptr) == NASDQN_INVALID_ARGUMENT);

  CHECK(train_to_end(t) == 24);
  REQUIRE(nasdqn_trainer_progress_get(t, &p) == NASDQN_OK);
  for (int k = 0; k < 3; ++k) {
    ended = 1;
    CHECK(nasdqn_trainer_step(t, &ended) == NASDQN_FAILED_PRECONDITION);
    CHECK(ended == 0);
  }
  nasdqn_trainer_progress after;
  REQUIRE(nasdqn_trainer_progress_get(t, &after) == NASDQN_OK);
  CHECK(after.total_steps == p.total_steps);
  CHECK(after.episodes_done == p.episodes_done);

  // policy_blob: NULL, every short capacity, exact and SIZE_MAX capacity.
  std::size_t blob_size = 0, written = 5;
  CHECK(nasdqn_trainer_policy_blob(nullptr, nullptr, 0, &written) == NASDQN_INVALID_ARGUMENT);
  CHECK(written == 5u);
  CHECK(nasdqn_trainer_policy_blob(t, nullptr, 0, nullptr) == NASDQN_INVALID_ARGUMENT);
  REQUIRE(nasdqn_trainer_policy_blob(t, nullptr, SIZE_MAX, &blob_size) == NASDQN_BUFFER_TOO_SMALL);
  for (std::size_t cap = 0; cap < blob_size; cap += 7) {
    Guarded out(cap, 1);
    written = 0;
    CHECK(nasdqn_trainer_policy_blob(t, out.data(), cap, &written) == NASDQN_BUFFER_TOO_SMALL);
    CHECK(written == blob_size);
    CHECK(out.untouched());
  }
  std::vector<std::uint8_t> blob(blob_size);
  for (std::size_t capacity : {blob_size, SIZE_MAX}) {
    Guarded out(blob_size, 2);
    CHECK(nasdqn_trainer_policy_blob(t, out.data(), capacity, &written) == NASDQN_OK);
    CHECK(written == blob_size);
    CHECK(out.guards_intact());
    std::memcpy(blob.data(), out.data(), blob_size);
  }
  std::vector<unsigned char> policy_storage;
  nasdqn_policy* policy = policy_of_blob(blob, &policy_storage);

  // q_values: NULLs, then every invalid class against the trainer's own
  // pendulum (max_speed 8), then the bounds, equal to the policy's bits.
  const float ok_obs[3] = {1.0f, 0.0f, 0.0f};
  float q[3] = {1.0f, 2.0f, 3.0f};
  CHECK(nasdqn_trainer_q_values(nullptr, ok_obs, q) == NASDQN_INVALID_ARGUMENT);
  for (float v : q) CHECK(bits(v) == kQuietNanBits);
  q[0] = q[1] = q[2] = 1.0f;
  CHECK(nasdqn_trainer_q_values(t, nullptr, q) == NASDQN_INVALID_ARGUMENT);
  for (float v : q) CHECK(bits(v) == kQuietNanBits);
  CHECK(nasdqn_trainer_q_values(t, ok_obs, nullptr) == NASDQN_INVALID_ARGUMENT);
  for (const std::vector<float>& o : invalid_observations(8.0f, nasdqn::kObservationTolerance)) {
    CAPTURE(o[0]);
    CAPTURE(o[1]);
    CAPTURE(o[2]);
    Guarded q_out(3 * sizeof(float), 0);
    CHECK(nasdqn_trainer_q_values(t, o.data(), reinterpret_cast<float*>(q_out.data())) ==
          NASDQN_INVALID_OBSERVATION);
    float got[3];
    std::memcpy(got, q_out.data(), sizeof got);
    for (float v : got) CHECK(bits(v) == kQuietNanBits);
    CHECK(q_out.guards_intact());
  }
  const float speed = 8.0f + nasdqn::kObservationTolerance, unit = 1.0f + nasdqn::kObservationTolerance;
  const float edges[][3] = {{unit, -unit, speed}, {-unit, unit, -speed}, {0.6f, 0.8f, -3.0f}};
  for (const auto& o : edges) {
    float q_trainer[3], q_policy[3];
    std::uint32_t action = 9;
    CHECK(nasdqn_trainer_q_values(t, o, q_trainer) == NASDQN_OK);
    CHECK(nasdqn_policy_act(policy, o, &action, q_policy) == NASDQN_OK);
    for (int j = 0; j < 3; ++j) CHECK(bits(q_trainer[j]) == bits(q_policy[j]));
  }
}

TEST_CASE("trainer act and tell: the caller's pendulum gives step's bits; hostile calls refused, nothing changed") {
  const nasdqn_trainer_config c = tiny_config();
  std::size_t need = 0;
  REQUIRE(nasdqn_trainer_storage_bytes(&c, &need) == NASDQN_OK);
  std::vector<unsigned char> stepped_storage(need), told_storage(need);
  nasdqn_trainer* stepped = nullptr;
  nasdqn_trainer* told = nullptr;
  REQUIRE(nasdqn_trainer_init(stepped_storage.data(), need, &c, &stepped) == NASDQN_OK);
  REQUIRE(nasdqn_trainer_init(told_storage.data(), need, &c, &told) == NASDQN_OK);
  CHECK(train_to_end(stepped) == 24);

  // The plant on the caller's side: the C configuration's pendulum (the
  // paper's physics, its horizon), reset from the seed's environment stream.
  nasdqn::PendulumConfig env;
  env.horizon = c.horizon;
  nasdqn::Rng env_rng = nasdqn::rng_for_stream(c.seed, nasdqn::RngStream::kEnvironment);
  const float nan_obs[3] = {1.0f, std::numeric_limits<float>::quiet_NaN(), 0.0f};
  std::uint32_t action = 7;
  int ended = 1;
  CHECK(nasdqn_trainer_act(nullptr, nan_obs, 3, &action) == NASDQN_INVALID_ARGUMENT);
  CHECK(action == NASDQN_SAFE_ACTION);
  CHECK(nasdqn_trainer_tell(nullptr, 0.0f, nan_obs, 3, 0, 0, &ended) == NASDQN_INVALID_ARGUMENT);
  CHECK(ended == 0);
  int steps = 0, episodes = 0;
  while (true) {
    nasdqn::PendulumState plant = nasdqn::pendulum_reset(env, env_rng);
    float obs[3];
    nasdqn::pendulum_observe(plant, obs);
    for (bool episode_over = false; !episode_over;) {
      // Refused before the act: a tell, a NaN, a wrong size, no action out.
      CHECK(nasdqn_trainer_tell(told, 0.0f, obs, 3, 0, 0, &ended) == NASDQN_FAILED_PRECONDITION);
      action = 7;
      CHECK(nasdqn_trainer_act(told, nan_obs, 3, &action) == NASDQN_NON_FINITE);
      CHECK(action == NASDQN_SAFE_ACTION);
      CHECK(nasdqn_trainer_act(told, obs, 2, &action) == NASDQN_INVALID_ARGUMENT);
      CHECK(nasdqn_trainer_act(told, obs, 3, nullptr) == NASDQN_INVALID_ARGUMENT);
      CHECK(nasdqn_trainer_act(told, nullptr, 3, &action) == NASDQN_INVALID_ARGUMENT);
      REQUIRE(nasdqn_trainer_act(told, obs, 3, &action) == NASDQN_OK);
      std::uint32_t again = 7;
      CHECK(nasdqn_trainer_act(told, obs, 3, &again) == NASDQN_FAILED_PRECONDITION);
      CHECK(again == NASDQN_SAFE_ACTION);
      nasdqn::PendulumStep out;
      REQUIRE(nasdqn::pendulum_step(env, &plant, action, &out).ok());
      // Refused before the tell: NaN, Inf, wrong sizes, flags other than 0/1.
      CHECK(nasdqn_trainer_tell(told, out.reward, nan_obs, 3, 0, 0, &ended) == NASDQN_NON_FINITE);
      CHECK(nasdqn_trainer_tell(told, std::numeric_limits<float>::infinity(), out.observation, 3, 0, 0, &ended) ==
            NASDQN_NON_FINITE);
      CHECK(nasdqn_trainer_tell(told, out.reward, out.observation, 4, 0, 0, &ended) == NASDQN_INVALID_ARGUMENT);
      CHECK(nasdqn_trainer_tell(told, out.reward, nullptr, 3, 0, 0, &ended) == NASDQN_INVALID_ARGUMENT);
      CHECK(nasdqn_trainer_tell(told, out.reward, out.observation, 3, 2, 0, &ended) == NASDQN_INVALID_ARGUMENT);
      CHECK(nasdqn_trainer_tell(told, out.reward, out.observation, 3, 0, -1, &ended) == NASDQN_INVALID_ARGUMENT);
      CHECK(ended == 0);
      REQUIRE(nasdqn_trainer_tell(told, out.reward, out.observation, 3, 0, out.done ? 1 : 0, &ended) == NASDQN_OK);
      ++steps;
      episode_over = ended == 1;
      std::memcpy(obs, out.observation, sizeof obs);
    }
    ++episodes;
    nasdqn_trainer_progress p;
    REQUIRE(nasdqn_trainer_progress_get(told, &p) == NASDQN_OK);
    if (p.finished) break;
  }
  CHECK(steps == 24);
  CHECK(episodes == 2);
  const float obs[3] = {1.0f, 0.0f, 0.0f};
  CHECK(nasdqn_trainer_act(told, obs, 3, &action) == NASDQN_FAILED_PRECONDITION);

  nasdqn_trainer_progress a, b;
  REQUIRE(nasdqn_trainer_progress_get(stepped, &a) == NASDQN_OK);
  REQUIRE(nasdqn_trainer_progress_get(told, &b) == NASDQN_OK);
  CHECK(bits(a.last_return) == bits(b.last_return));
  CHECK(a.total_steps == b.total_steps);
  CHECK(a.switches == b.switches);
  std::size_t size_a = 0, size_b = 0;
  REQUIRE(nasdqn_trainer_policy_blob(stepped, nullptr, 0, &size_a) == NASDQN_BUFFER_TOO_SMALL);
  REQUIRE(nasdqn_trainer_policy_blob(told, nullptr, 0, &size_b) == NASDQN_BUFFER_TOO_SMALL);
  REQUIRE(size_a == size_b);
  std::vector<std::uint8_t> blob_a(size_a), blob_b(size_b);
  REQUIRE(nasdqn_trainer_policy_blob(stepped, blob_a.data(), size_a, &size_a) == NASDQN_OK);
  REQUIRE(nasdqn_trainer_policy_blob(told, blob_b.data(), size_b, &size_b) == NASDQN_OK);
  CHECK(blob_a == blob_b);
}

TEST_CASE("a CartPole trainer through C: 4 observations, 2 actions, its box, its blob names its plant") {
  nasdqn_trainer_config c = tiny_config();
  c.plant = NASDQN_PLANT_CARTPOLE;
  const char* message = nullptr;
  REQUIRE(nasdqn_trainer_config_check(&c, &message) == NASDQN_OK);
  nasdqn_trainer_config bad = c;
  bad.plant = NASDQN_PLANT_EXTERNAL + 1;  // past the last plant
  CHECK(nasdqn_trainer_config_check(&bad, &message) == NASDQN_INVALID_ARGUMENT);
  CHECK(std::string(message).find("plant") != std::string::npos);
  std::size_t need = 0;
  CHECK(nasdqn_trainer_storage_bytes(&bad, &need) == NASDQN_INVALID_ARGUMENT);
  REQUIRE(nasdqn_trainer_storage_bytes(&c, &need) == NASDQN_OK);
  std::vector<unsigned char> storage(need);
  nasdqn_trainer* t = nullptr;
  REQUIRE(nasdqn_trainer_init(storage.data(), storage.size(), &c, &t) == NASDQN_OK);

  nasdqn::PlantConfig plant;
  plant.kind = nasdqn::PlantKind::kCartPole;
  nasdqn::Rng env_rng = nasdqn::rng_for_stream(c.seed, nasdqn::RngStream::kEnvironment);
  int episodes = 0;
  while (episodes < 2) {
    nasdqn::PlantState s = nasdqn::plant_reset(plant, env_rng);
    float obs[4];
    nasdqn::plant_observe(plant, s, obs);
    for (int ended = 0; !ended;) {
      std::uint32_t action = 9;
      CHECK(nasdqn_trainer_act(t, obs, 3, &action) == NASDQN_INVALID_ARGUMENT);  // a pendulum's size
      REQUIRE(nasdqn_trainer_act(t, obs, 4, &action) == NASDQN_OK);
      REQUIRE(action < 2u);
      const nasdqn::PlantStep out = nasdqn::plant_step(plant, &s, action);
      REQUIRE(nasdqn_trainer_tell(t, out.reward, out.observation, 4, out.terminated ? 1 : 0, out.truncated ? 1 : 0,
                                  &ended) == NASDQN_OK);
      std::memcpy(obs, out.observation, sizeof obs);
    }
    ++episodes;
  }
  // Q-values: 2 per observation, refused outside the box (x beyond 4.8).
  float q[3] = {5.0f, 5.0f, 5.0f};
  const float upright[4] = {0.0f, 0.0f, 0.01f, 0.0f};
  REQUIRE(nasdqn_trainer_q_values(t, upright, q) == NASDQN_OK);
  CHECK(std::isfinite(q[0]));
  CHECK(std::isfinite(q[1]));
  CHECK(q[2] == 5.0f);  // only two written
  const float far[4] = {5.0f, 0.0f, 0.0f, 0.0f};
  CHECK(nasdqn_trainer_q_values(t, far, q) == NASDQN_INVALID_OBSERVATION);
  CHECK(bits(q[0]) == kQuietNanBits);
  CHECK(bits(q[1]) == kQuietNanBits);
  CHECK(q[2] == 5.0f);

  // Its blob is a CartPole policy: the plant by number and by name.
  std::size_t blob_size = 0;
  REQUIRE(nasdqn_trainer_policy_blob(t, nullptr, 0, &blob_size) == NASDQN_BUFFER_TOO_SMALL);
  std::vector<std::uint8_t> blob(blob_size);
  REQUIRE(nasdqn_trainer_policy_blob(t, blob.data(), blob.size(), &blob_size) == NASDQN_OK);
  std::vector<unsigned char> policy_storage;
  nasdqn_policy* policy = policy_of_blob(blob, &policy_storage);
  std::uint32_t kind = 7;
  const char* name = nullptr;
  REQUIRE(nasdqn_policy_plant(policy, &kind, &name) == NASDQN_OK);
  CHECK(kind == NASDQN_PLANT_CARTPOLE);
  CHECK(std::string(name) == "cartpole");
  CHECK(nasdqn_policy_plant(policy, nullptr, &name) == NASDQN_INVALID_ARGUMENT);
  CHECK(nasdqn_policy_plant(nullptr, &kind, nullptr) == NASDQN_INVALID_ARGUMENT);
  std::uint32_t action = 9;
  float pq[2];
  CHECK(nasdqn_policy_act(policy, far, &action, pq) == NASDQN_INVALID_OBSERVATION);
  CHECK(action == 0u);  // CartPole's safe action by convention
  REQUIRE(nasdqn_policy_act(policy, upright, &action, pq) == NASDQN_OK);
  float tq[2];
  REQUIRE(nasdqn_trainer_q_values(t, upright, tq) == NASDQN_OK);
  CHECK(bits(pq[0]) == bits(tq[0]));
  CHECK(bits(pq[1]) == bits(tq[1]));
}
