// `nasdqn export`: a finished run's final policy as a blob or as a C++ header.
#include <algorithm>
#include <cstdio>
#include <string>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "host/host.h"
#include "common/text_parse.h"
#include "run/kept_policies.h"
#include "run/policy_file.h"
#include "common/run_files.h"

namespace nasdqn_app {

int cmd_export(int argc, char** argv, int first) {
  Args args(argc, argv, first);
  std::string run, format, out, name_space;
  bool post_update = false;
  float within = 0.0f;
  while (!args.done()) {
    if (args.peek() == "--help" || args.peek() == "-h") {
      std::fputs(
          "usage: nasdqn export --run DIR/runs/AGENT-seedK --format blob|header --out FILE\n"
          "                     [--namespace NAME] [--post-update | --smallest-within X]\n"
          "\n"
          "Exports the final policy of a finished run, DIR/policies/AGENT-seedK.policy (the\n"
          "network the run trained in its last interval, written when the run finished),\n"
          "after validating it:\n"
          "  --format blob     the policy blob itself (format in lib/include/nasdqn/policy.h),\n"
          "                    for nasdqn_policy_init_blob / nasdqn::policy_init_from_blob\n"
          "  --format header   a C++17 header: kArch, kParamCount, the weights as a constexpr\n"
          "                    array of hexadecimal float literals (exact) and make_policy(),\n"
          "                    which builds a nasdqn::Policy over them with no loader or copy\n"
          "  --namespace NAME  the header's namespace (default policy_AGENT_seedK)\n"
          "  --post-update     export instead the network Algorithm 1's update after the final\n"
          "                    episode switched to (AGENT-seedK-post-update.policy: transferred,\n"
          "                    never trained; only runs whose final update switched have one)\n"
          "  --smallest-within X  grow runs: export instead the smallest network the run kept\n"
          "                    whose training evaluation is within X% of the best one's gain\n"
          "                    over the random policy (what --set deploy.smallest_within=X\n"
          "                    deploys; X in (0, 100]); prints which one it chose\n"
          "Exit 0 when FILE was written, 2 for bad input, 1 when FILE cannot be written.\n",
          stdout);
      return kExitOk;
    }
    std::string v;
    bool missing = false;
    if (args.option("--run", &v, &missing)) {
      if (missing || v.empty()) return usage_error("export", "--run needs DIR/runs/AGENT-seedK");
      run = v;
    } else if (args.option("--format", &v, &missing)) {
      if (missing || (v != "blob" && v != "header")) {
        return usage_error("export", "--format takes blob or header, got '" + (missing ? std::string() : v) + "'");
      }
      format = v;
    } else if (args.option("--out", &v, &missing)) {
      if (missing || v.empty()) return usage_error("export", "--out needs a file name");
      out = v;
    } else if (args.option("--namespace", &v, &missing)) {
      if (missing || !is_identifier(v)) {
        return usage_error("export", "--namespace takes a C++ identifier, got '" + (missing ? std::string() : v) + "'");
      }
      name_space = v;
    } else if (args.flag("--post-update")) {
      post_update = true;
    } else if (args.option("--smallest-within", &v, &missing)) {
      if (missing || !parse_f32(v, &within) || !(within > 0.0f && within <= 100.0f)) {
        return usage_error("export", "--smallest-within takes a percentage in (0, 100], got '" +
                                         (missing ? std::string() : v) + "'");
      }
    } else {
      return usage_error("export", "unknown option '" + args.peek() + "' (see nasdqn export --help)");
    }
  }
  if (run.empty() || format.empty() || out.empty()) {
    return usage_error("export", "--run, --format and --out are required");
  }
  if (post_update && within > 0.0f) return usage_error("export", "--post-update and --smallest-within exclude each other");
  std::string dir, stem, error;
  if (!parse_run_dir(run, &dir, &stem, &error)) return usage_error("export", error);
  std::string path = post_update ? post_update_policy_path(dir, stem) : policy_path(dir, stem);
  if (within > 0.0f) {
    KeptPolicies kept;
    if (!read_kept_policies(dir, stem, &kept, &error)) return usage_error("export", error);
    const int pick = pick_smallest_within(kept, within);
    if (pick < 0) return usage_error("export", stem + " kept no networks to choose from");
    path = kept_policy_path(dir, stem, static_cast<unsigned>(pick));
    char name[24];
    nasdqn::arch_name(kept.archs[static_cast<std::size_t>(pick)], name, sizeof name);
    std::fprintf(stderr, "nasdqn export: smallest within %s%%: %s (training evaluation %s, best %s)\n",
                 format_float(within).c_str(), name, format_float(kept.train_evals[static_cast<std::size_t>(pick)]).c_str(),
                 format_float(*std::max_element(kept.train_evals.begin(), kept.train_evals.end())).c_str());
  }
  if (!nasdqn_host::path_exists(path)) {
    if (post_update && nasdqn_host::path_exists(policy_path(dir, stem))) {
      return usage_error("export", "no post-update policy for " + stem +
                                       ": its final architecture update did not switch, so " +
                                       policy_path(dir, stem) + " is the only network");
    }
    return usage_error("export", "no policy for " + stem + ": " + path + " does not exist (has the run finished?)");
  }
  LoadedPolicy policy;
  if (!load_policy_file(path, &policy, &error)) return usage_error("export", error);
  if (name_space.empty()) {
    name_space = "policy_";
    for (const char c : stem) {
      const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
      name_space += keep ? c : '_';
    }
  }
  const std::string text = format == "blob" ? policy.blob : policy_header(policy, name_space, path);
  if (!nasdqn_host::write_file_atomic(out, text, &error)) {
    std::fprintf(stderr, "nasdqn export: %s\n", error.c_str());
    return kExitFailure;
  }
  char arch[24];
  nasdqn::arch_name(policy.policy.net.arch, arch, sizeof arch);
  std::fprintf(stderr, "nasdqn export: wrote %s (%s, %s)\n", out.c_str(), format.c_str(), arch);
  return kExitOk;
}

}  // namespace nasdqn_app
