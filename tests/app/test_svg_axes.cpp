// Chart axes: nice ticks, and well-formed output on degenerate ranges.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "markup_check.h"
#include "report/return_metrics.h"
#include "svg/svg_axes.h"
#include "svg/svg_plot.h"

using namespace nasdqn_app;
using markup_check::check_svg;

TEST_CASE("axes: nice ticks, and no stall on ranges of a few ulps or non-finite ranges") {
  const Ticks t = nice_ticks(1.0, 2000.0, 8);
  CHECK(t.lo == 0.0);
  CHECK(t.hi == 2000.0);
  CHECK(t.step == 200.0);
  CHECK(t.values.size() == 11);
  CHECK(tick_label(0.25, 0.05) == "0.25");
  CHECK(tick_label(-0.0, 0.5) == "0.0");
  const Ticks tiny = nice_ticks(1.0, std::nextafter(1.0, 2.0), 6);
  CHECK(tiny.values.size() < 20);
  CHECK(nice_ticks(-1e308, 1e308, 6).values.size() < 20);
  CHECK(nice_ticks(std::nan(""), 1.0, 6).values.size() < 20);

  // A rolling mean of a constant 0.1 differs from 0.1 in the last bits.
  LineChart chart;
  chart.frame.title = "flat";
  LineSeries s;
  s.label = "flat";
  s.colour = "#000000";
  for (int e = 1; e <= 300; ++e) s.x.push_back(e);
  s.y = rolling_mean(std::vector<double>(300, 0.1), 50);
  chart.series.push_back(s);
  check_svg(render_line_chart(chart), "flat line chart");
}
