#include "report/report_html.h"

#include "report/cost_plane.h"
#include "report/published_results.h"
#include "report/report_format.h"
#include "report/transfer_table.h"
#include "report/report_tables.h"

namespace nasdqn_app {
namespace {

const char* const kStyle =
    "body{font-family:DejaVu Sans,Arial,sans-serif;font-size:15px;line-height:1.45;color:#222;"
    "max-width:1060px;margin:2em auto;padding:0 1em}"
    "h1{font-size:1.7em}h2{font-size:1.3em;margin-top:2em;border-bottom:1px solid #ddd}"
    "h3{font-size:1.05em;margin-top:1.4em}"
    "table{border-collapse:collapse;margin:.6em 0;font-size:14px}"
    "th,td{border:1px solid #ccc;padding:3px 8px;text-align:right}"
    "th:first-child,td:first-child{text-align:left}th{background:#f2f2f2}"
    "table.params td{text-align:left;font-family:monospace}table.claims td,table.claims th{text-align:left}"
    "li.claim{margin-bottom:.6em}.verdict{font-weight:bold}"
    ".supported{color:#1b7837}.not-supported{color:#b2182b}.inconclusive{color:#8a6d00}"
    "figure{margin:1.5em 0}figcaption{font-size:14px;color:#444;max-width:900px}"
    "svg{max-width:100%;height:auto}.warn{color:#8a6d00}";


const char* verdict_class(Verdict v) {
  switch (v) {
    case Verdict::kSupported: return "supported";
    case Verdict::kNotSupported: return "not-supported";
    case Verdict::kInconclusive: return "inconclusive";
  }
  return "inconclusive";
}

}  // namespace

std::string html_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                       const char* css_class) {
  std::string out = css_class != nullptr ? "<table class=\"" + std::string(css_class) + "\">\n" : "<table>\n";
  out += "<thead><tr>";
  for (const std::string& h : header) out += "<th>" + html_escape(h) + "</th>";
  out += "</tr></thead>\n<tbody>\n";
  for (const auto& row : rows) {
    out += "<tr>";
    for (const std::string& cell : row) out += "<td>" + html_escape(cell) + "</td>";
    out += "</tr>\n";
  }
  return out + "</tbody>\n</table>\n";
}

std::string report_html(const ReportContents& report, const std::vector<Figure>& figures) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  out += "<title>NAS-DQN experiment report</title>\n<style>" + std::string(kStyle) + "</style>\n</head>\n<body>\n";
  out += "<h1>NAS-DQN experiment report</h1>\n";
  out += "<p>" + html_escape(std::to_string(report.run_metrics.size()) + " runs of " + std::to_string(report.agents.size()) +
                             " agents:");
  for (const AgentSummary& a : report.agents) {
    out += " " + html_escape(a.label + " (" + std::to_string(a.seeds.size()) +
                             (a.seeds.size() == 1 ? " seed)" : " seeds)"));
  }
  out += ".</p>\n";

  // What a reader wants first: the result. Then the claims as a verdict
  // table (the rules folded away), the per-metric detail, and the
  // parameters last, folded.
  out += "<h2 id=\"headline\">Result</h2>\n";
  out += html_table(headline_header(), headline_rows(report));
  for (const Figure& f : figures) {
    if (f.file_name != "learning_curves.svg") continue;
    out += "<figure id=\"top-" + html_escape(f.file_name) + "\">\n" + f.svg + "<figcaption>" +
           html_escape(f.file_name + ": " + f.caption) + "</figcaption>\n</figure>\n";
  }

  out += "<h2 id=\"claims\">Claims of the paper, judged by these runs</h2>\n";
  out += "<table class=\"claims\">\n<thead><tr><th>claim</th><th>verdict</th><th>the deciding numbers</th></tr></thead>\n<tbody>\n";
  for (const ClaimResult& c : report.claims) {
    out += "<tr><td>(" + html_escape(c.id) + ") " + html_escape(c.claim) + "</td><td class=\"verdict " +
           verdict_class(c.verdict) + "\">" + html_escape(verdict_phrase(c)) + "</td><td>" + html_escape(c.evidence) +
           "</td></tr>\n";
  }
  out += "</tbody>\n</table>\n<details><summary>How each verdict follows from the numbers</summary>\n<ul>\n";
  for (const ClaimResult& c : report.claims) out += "<li>(" + html_escape(c.id) + ") " + html_escape(c.rule) + "</li>\n";
  out += "</ul>\n</details>\n";

  out += "<h2 id=\"summary\">Per-agent summary across seeds</h2>\n<ul>\n";
  for (const std::string& note : method_notes(report.options)) out += "<li>" + html_escape(note) + "</li>\n";
  out += "</ul>\n";
  for (const MetricColumn& metric : summary_metrics(report.options)) {
    out += "<h3>" + html_escape(metric.title) + "</h3>\n";
    out += html_table(metric_table_header(), metric_table_rows(report, metric));
  }
  const std::vector<PublishedResult> published = published_dqn_results(report.options.gymnasium_id);
  if (!published.empty()) {
    out += "<h3>Published DQN results on " + html_escape(report.options.gymnasium_id) + "</h3>\n<p>" +
           html_escape(kPublishedNote) + "</p>\n";
    out += html_table(published_table_header(), published_table_rows(published));
  }
  out += "<h3>P(NAS-DQN beats agent) on final_mean</h3>\n";
  if (find_agent(report.agents, "nas") == nullptr) {
    out += "<p>No NAS-DQN runs.</p>\n";
  } else {
    out += html_table({"agent", "P(NAS-DQN beats agent)"}, p_beat_rows(report));
  }

  out += "<h3 id=\"switch-cost\">Cost of a switch</h3>\n<p>" + html_escape(switch_cost_note(report.options)) +
         " Figure: <a href=\"#switch_dip.svg\">switch_dip.svg</a>.</p>\n";
  out += html_table(switch_cost_table_header(), switch_cost_table_rows(report));
  const std::vector<std::vector<std::string>> transfers = transfer_table_rows(report);
  if (!transfers.empty()) {
    out += "<h3 id=\"transfer\">Transfer on a switch</h3>\n<p>" + html_escape(kTransferTableNote) + "</p>\n";
    out += html_table(transfer_table_header(), transfers);
  }

  out += "<h3 id=\"cost-per-action\">Cost per action of the deployed network</h3>\n<p>" +
         html_escape(kCostTableNote) + " Figure: <a href=\"#cost_plane.svg\">cost_plane.svg</a>.</p>\n";
  out += html_table(cost_table_header(), cost_table_rows(report));

  out += "<h2 id=\"runs\">Runs</h2>\n";
  out += html_table(run_table_header(), run_table_rows(report));

  out += "<h2 id=\"figures\">Figures</h2>\n";
  for (const Figure& f : figures) {
    out += "<figure id=\"" + html_escape(f.file_name) + "\">\n" + f.svg + "<figcaption>" +
           html_escape(f.file_name + ": " + f.caption) + "</figcaption>\n</figure>\n";
  }

  out += "<h2 id=\"parameters\">Parameters</h2>\n";
  if (report.params.empty()) {
    out += "<p>No config.json in the run directory.</p>\n";
  } else {
    std::vector<std::vector<std::string>> rows;
    // Floats in their shortest round-trip form (config.json keeps %.9g).
    for (const auto& p : report.params) rows.push_back({p.first, shortest_float_text(p.second)});
    out += "<details><summary>" + std::to_string(rows.size()) + " parameters (config.json)</summary>\n" +
           html_table({"parameter", "value"}, rows, "params") + "</details>\n";
  }

  if (!report.warnings.empty()) {
    out += "<h2 id=\"warnings\">Warnings</h2>\n<ul class=\"warn\">\n";
    for (const std::string& w : report.warnings) out += "<li>" + html_escape(w) + "</li>\n";
    out += "</ul>\n";
  }
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace nasdqn_app
