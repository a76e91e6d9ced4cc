// Test and measurement image: the executed-instruction cost of one
// nasdqn::policy_act call for the 9 ReLU shapes of `nasdqn bench --act`
// (the workload is act_cost.h, shared with the host test), the M4F columns
// of "Cost of one action" in platform/cortex-m/README.md, and of one
// policy_act_checked call (the observation check's cost is the difference).
//
// qemu-system-arm models no cycles and its DWT cycle counter reads 0, so
// the image counts instructions instead: under `-icount shift=0` every
// instruction advances virtual time by exactly 1 ns, and SysTick (clocked
// from the processor clock, CLKSOURCE = 1) counts that virtual time. The
// image calibrates the tick against a loop of known length (2 instructions
// per iteration) and refuses to measure when two calibrations disagree:
// without -icount, virtual time follows the host's clock and the counts
// would be noise. Per shape it times kCalls calls of policy_act and the same
// loop with the call left out, and reports the difference per call
// (argument setup, call, body, return; the loop and the timer reads
// cancel). Quantisation is one tick (40 instructions at the 25 MHz qemu
// gives the MPS2) over kCalls calls: a fraction of an instruction.
//
// The same loop calling policy_act_checked (observation check, then the
// same forward pass) gives the cost of the check: a second line per shape.
//
// Output, two lines per shape, then `golden: <8 hex>`:
//   act 2x32 weights 1283 instructions 22346 q 1a2b3c4d
//   act-checked 2x32 instructions 22391
// q is act_cost::q_hash, the combined hash act_cost::combined_hash; both
// must equal tests/golden/m4_act_cost.txt (run_act_cost.sh checks them and
// the plausibility of the counts; the counts themselves depend on the
// compiler and are not golden).
//
// The 4x128 network's 197 KiB of weights exceed the 128 KiB RAM budget, so
// they sit in the board's PSRAM, like fw_scenario_golden's storage; the
// emulator charges no wait states, so placement does not move the counts.
#include <cstdint>

#include "act_cost.h"
#include "port.h"
#include "text.h"

namespace {
// Calls per loop: 2 x 256 x 4x128's ~0.8 M instructions is ~4e8
// instructions, a few seconds of emulation per image.
constexpr std::uint32_t kCalls = 256;
// Calibration: the difference between kSpinLong and kSpinShort iterations
// of the 2-instruction loop, 2,000,000 instructions.
constexpr std::uint32_t kSpinShort = 1000;
constexpr std::uint32_t kSpinLong = kSpinShort + 1000000;
constexpr std::uint64_t kCalibrationInstructions = 2u * (kSpinLong - kSpinShort);

__attribute__((section(".psram"))) alignas(64) float g_params[act_cost::kMaxParams];
float g_scratch[act_cost::kMaxScratchFloats];
float g_observations[3 * act_cost::kRing];
nasdqn::Policy g_policy;
volatile std::uint32_t g_sink;

// SysTick (ARMv7-M system timer): a 24-bit down-counter.
volatile std::uint32_t& syst_csr() { return *reinterpret_cast<volatile std::uint32_t*>(0xE000E010u); }
volatile std::uint32_t& syst_rvr() { return *reinterpret_cast<volatile std::uint32_t*>(0xE000E014u); }
volatile std::uint32_t& syst_cvr() { return *reinterpret_cast<volatile std::uint32_t*>(0xE000E018u); }
constexpr std::uint32_t kTickMask = 0xFFFFFFu;

void systick_start() {
  syst_rvr() = kTickMask;
  syst_cvr() = 0u;                   // any write clears the counter and COUNTFLAG
  syst_csr() = (1u << 2) | (1u << 0);  // processor clock, enabled, no interrupt
}

std::uint32_t systick_now() { return syst_cvr(); }

// Ticks since `from` for an interval shorter than one wrap (2^24 ticks,
// 671 M instructions at 40 per tick).
std::uint32_t ticks_since(std::uint32_t from, std::uint32_t now) { return (from - now) & kTickMask; }

// Exactly 2 instructions per iteration (subs, bne), whatever the -O level.
__attribute__((noinline)) std::uint32_t spin_ticks(std::uint32_t iterations) {
  const std::uint32_t start = systick_now();
  asm volatile(
      "1: subs %0, %0, #1\n\t"
      "bne 1b"
      : "+r"(iterations)
      :
      : "cc");
  return ticks_since(start, systick_now());
}

enum class Call { kNone, kUnchecked, kChecked };

// kCalls iterations over the observation ring, with the policy_act call,
// the policy_act_checked call (its status consumed as a firmware would) or
// neither; the timer is read after every call, so no interval can wrap
// however long one call takes, and the per-iteration reads are the same in
// every variant.
template <Call kCall>
__attribute__((noinline)) std::uint32_t loop_ticks(nasdqn::Policy& policy, const float* observations) {
  std::uint32_t sink = 0;
  std::uint32_t ticks = 0;
  std::uint32_t previous = systick_now();
  for (std::uint32_t k = 0; k < kCalls; ++k) {
    const float* observation = observations + 3u * (k & (act_cost::kRing - 1u));
    if constexpr (kCall == Call::kUnchecked) {
      sink += nasdqn::policy_act(policy, observation);
    } else if constexpr (kCall == Call::kChecked) {
      std::uint32_t action = 0;
      const nasdqn::Status st = nasdqn::policy_act_checked(policy, observation, &action, nullptr);
      sink += st.ok() ? action : 1000u;
    } else {
      asm volatile("" : "+r"(sink) : "r"(observation), "r"(&policy) : "memory");
    }
    const std::uint32_t now = systick_now();
    ticks += ticks_since(previous, now);
    previous = now;
  }
  g_sink = sink;
  return ticks;
}

// Instructions per call from the two loops' ticks and the calibration c1
// (ticks of kCalibrationInstructions): ticks x (instructions per tick) /
// calls, rounded to nearest.
std::uint32_t per_call(std::uint32_t with_call, std::uint32_t without, std::uint32_t c1) {
  const std::uint64_t ticks = with_call > without ? with_call - without : 0u;
  const std::uint64_t denominator = static_cast<std::uint64_t>(c1) * kCalls;
  return static_cast<std::uint32_t>((ticks * kCalibrationInstructions + denominator / 2u) / denominator);
}

void write_line(const char* a, std::uint32_t v, const char* b) {
  char num[11];
  fw::dec32(v, num);
  port_write(a);
  port_write(num);
  port_write(b);
}
}  // namespace

int main() {
  systick_start();
  // Two calibrations of the same 2,000,000 instructions, one of twice as
  // many: under -icount all three are exact to a tick.
  const std::uint32_t c1 = spin_ticks(kSpinLong) - spin_ticks(kSpinShort);
  const std::uint32_t c2 = spin_ticks(kSpinLong) - spin_ticks(kSpinShort);
  const std::uint32_t c4 = spin_ticks(2u * kSpinLong - kSpinShort) - spin_ticks(kSpinShort);
  write_line("calibration: 2000000 instructions = ", c1, " SysTick ticks\n");
  const std::uint32_t d12 = c1 > c2 ? c1 - c2 : c2 - c1;
  const std::uint32_t d4 = c4 > 2u * c1 ? c4 - 2u * c1 : 2u * c1 - c4;
  if (c1 == 0u || d12 > 1u || d4 > 2u) {
    port_write("FAIL: SysTick does not follow the instruction count (run under qemu -icount shift=0)\n");
    return 1;
  }

  char hex[9];
  char name[24];
  std::uint32_t hashes[act_cost::kShapeCount];
  for (int s = 0; s < act_cost::kShapeCount; ++s) {
    const nasdqn::ArchConfig& arch = act_cost::kShapes[s];
    const nasdqn::Status st =
        act_cost::setup(arch, g_params, g_scratch, sizeof g_scratch, g_observations, &g_policy);
    if (!st.ok()) {
      port_write("setup failed: ");
      port_write(st.message);
      port_write("\n");
      return 1;
    }
    const std::uint32_t with_call = loop_ticks<Call::kUnchecked>(g_policy, g_observations);
    const std::uint32_t with_checked = loop_ticks<Call::kChecked>(g_policy, g_observations);
    const std::uint32_t without = loop_ticks<Call::kNone>(g_policy, g_observations);
    const std::uint32_t instructions = per_call(with_call, without, c1);
    const std::uint32_t instructions_checked = per_call(with_checked, without, c1);
    bool agrees = false;
    hashes[s] = act_cost::q_hash(g_policy, g_observations, &agrees);
    if (!agrees) {
      port_write("FAIL: policy_act or policy_act_checked differs from policy_q_values\n");
      return 1;
    }
    nasdqn::arch_name(arch, name, sizeof name);
    for (char* p = name; *p != '\0'; ++p) {
      if (*p == '-') {  // "2x32-relu" -> "2x32"
        *p = '\0';
        break;
      }
    }
    port_write("act ");
    port_write(name);
    write_line(" weights ", static_cast<std::uint32_t>(nasdqn::param_count(arch)), "");
    write_line(" instructions ", instructions, " q ");
    fw::hex32(hashes[s], hex);
    port_write(hex);
    port_write("\n");
    port_write("act-checked ");
    port_write(name);
    write_line(" instructions ", instructions_checked, "\n");
  }
  fw::hex32(act_cost::combined_hash(hashes), hex);
  port_write("golden: ");
  port_write(hex);
  port_write("\n");
  return 0;
}
