// "Transfer on a switch": per agent, what the switches' weight transfers
// kept, pooled over every switch of every run (the decisions files' transfer
// columns, run_files.h). It is the record behind the cost of a switch: a
// large dip with a small drift after distillation points at exploration or
// pruning, not at the transfer.
#pragma once

#include <string>
#include <vector>

#include "report/report_contents.h"

namespace nasdqn_app {

// The sentence under the table's title.
constexpr const char* kTransferTableNote =
    "Every switch of every run, pooled: relative Q drift = sqrt(sum (Q_old - Q_new)^2 / sum Q_old^2) over the "
    "probe states, greedy agreement = share of probes where both networks pick the same action, each right "
    "after the weight transfer and after distillation (equal when the mode does not distil); exact = "
    "transfers the preserve mode made function-preserving; refused = switches the guard kept from happening.";

std::vector<std::string> transfer_table_header();

// One row per agent with at least one switched or refused decision row.
std::vector<std::vector<std::string>> transfer_table_rows(const ReportContents& report);

}  // namespace nasdqn_app
