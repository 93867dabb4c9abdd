// `kingpin replay --plot`: camber and toe against log time, one line per
// corner (valid rows only), described as a view::Figure.
#pragma once

#include <string>
#include <vector>

#include "common/scratch_dir.hpp"
#include "replay/replay.hpp"
#include "view/figure.hpp"

namespace kingpin::host {

// The page, its data written into `dir` (which must outlive the drawing);
// time is seconds since `start_us`. std::runtime_error when no row is
// valid or the data cannot be written.
view::Figure replay_figure(ScratchDir& dir, const std::string& title, uint64_t start_us,
                           const std::vector<ReplayRow>& rows);

}  // namespace kingpin::host
