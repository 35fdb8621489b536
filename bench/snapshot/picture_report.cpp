// What the pictures and pages of real motions tell a reader (docs/method.md,
// "What the pictures show"): the checks on trajectories, reading direction,
// heads and page fill, measured over many files at once.
//
//   picture_report FILE.bvh...   (e.g. ../shared/data/*/*.bvh ../shared/data/*/data/*.bvh)
//
// Per file it builds the snapshot tree and plans the default and the --fit
// comic on a4-storyboard and letter-landscape, then reports, per dataset (the
// folder a file lies in):
// - trajectories: over every node, how far each drawn trajectory moves in
//   the picture, as a fraction of the most-moving body point's path in that
//   node; a trajectory below kStillFraction counts as "says nothing" unless
//   no second body part moves more than that (body parts: points at least
//   kPartSeparation body heights apart along the bones, or of different
//   subjects);
// - two subjects (files with two ROOTs, e.g. joined by
//   bench/join_subjects.py): the panels of the default comic where
//   both move (some point of each travels 0.1 body heights) and those that
//   show a trajectory of each;
// - reading direction: for motions whose body centre travels at least one
//   body height, whether the root's picture shows that travel left to right,
//   and the share of travelling panels of the default comic that do;
// - fill: the share of the layout's content area panels cover, on every page
//   but the last of the default comic and on the page of every --fit comic
//   of three or more panels, planned as the command plans (with a floor map
//   in the header where one is shown, which the panels then do not cover).
// Paths are measured in the picture plane of each node's view, on frames at
// most 1/30 s apart (what a reader sees of a path, without sensor jitter).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "dyncomic/compose/complexity_cuts.h"
#include "dyncomic/compose/page_planner.h"
#include "dyncomic/document/floor_map.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/motion/load.h"
#include "dyncomic/snapshot/body_analysis.h"
#include "dyncomic/snapshot/snapshot_builder.h"
#include "dyncomic/tree/tree_builder.h"

namespace {

using namespace dyncomic;

// A drawn trajectory moving less than this share of the most-moving body
// point's path says nothing (the 5%).
constexpr double kStillFraction = 0.05;
// Two moving points at least this many body heights apart along the bones
// belong to different body parts (docs/method.md, "Trajectories").
constexpr double kPartSeparation = 0.6;
// A motion travels when its body centre moves at least one body height.
constexpr double kTravellingMotion = 1.0;
// A panel travels when its body centre moves at least a quarter body height
// on the floor (half a step).
constexpr double kTravellingPanel = 0.25;
// Pages the panels must fill, share of the content area.
constexpr double kMinFill = 0.55;

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

struct Screen {
  Eigen::Vector3d right, up;
};

Screen screen_of(const Snapshot& s) {
  const Eigen::Vector3d n = s.view_direction.normalized();
  Eigen::Vector3d up = s.screen_up - s.screen_up.dot(n) * n;
  up.normalize();
  return {up.cross(n), up};
}

std::vector<int> sampled_frames(const Poses& poses, FrameRange range) {
  const int step = std::max(1, static_cast<int>(std::lround((1.0 / 30.0) / poses.frame_time)));
  std::vector<int> frames;
  for (int f = range.first; f <= range.last; f += step) frames.push_back(f);
  if (frames.back() != range.last) frames.push_back(range.last);
  return frames;
}

double picture_path(const Poses& poses, int joint, const std::vector<int>& frames,
                    const Screen& screen) {
  double length = 0;
  for (std::size_t k = 1; k < frames.size(); ++k) {
    const Eigen::Vector3d d = poses.at(frames[k], joint) - poses.at(frames[k - 1], joint);
    length += std::hypot(d.dot(screen.right), d.dot(screen.up));
  }
  return length;
}

Eigen::Vector3d body_centre(const Poses& poses, const BodyModel& body, int f) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int k = 0; k < body.point_count(); ++k) c += body.weights[k] * poses.at(f, body.points[k]);
  return c;
}

// Distances along the bones between body points (body heights); infinite
// across subjects.
std::vector<std::vector<double>> bone_distances(const Poses& poses, const BodyModel& body) {
  const int n = poses.joint_count();
  std::vector<std::vector<double>> d(n, std::vector<double>(n, INFINITY));
  for (int j = 0; j < n; ++j) d[j][j] = 0;
  for (int j = 0; j < n; ++j) {
    if (poses.parents[j] < 0 || !poses.is_bone[j]) continue;
    const int p = poses.parents[j];
    const double l = (poses.at(0, j) - poses.at(0, p)).norm() / poses.body_height;
    d[j][p] = d[p][j] = std::min(d[j][p], l);
  }
  // Floyd–Warshall over at most a few hundred joints.
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i)
      if (std::isfinite(d[i][k]))
        for (int j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
  (void)body;
  return d;
}

struct DatasetReport {
  int files = 0;
  int trajectories = 0, still = 0, still_excused = 0;
  std::vector<double> moved_share;  // drawn path / most-moving point's path
  int still_space = 0;              // the same measured in space, not in the picture
  int two_subject_files = 0, both_move = 0, both_shown = 0;
  int travelling = 0, root_reads = 0;
  int travelling_panels = 0, panels_reading = 0;
  int motions_80 = 0;
  std::vector<double> panel_share_per_motion;
};

struct FillReport {
  std::vector<double> default_fill, last_fill, fit_fill;
  int default_pages = 0, fit_pages = 0;
  int with_map = 0;  // motions whose pages show a floor map
};

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, DatasetReport> reports;
  std::map<std::string, FillReport> fills;
  std::vector<std::string> worst;
  const DataDirs dirs{DYNCOMIC_SOURCE_DIR};  // the shipped layouts
  const Layout layouts[] = {load_layout("a4-storyboard", dirs),
                            load_layout("letter-landscape", dirs)};
  for (int a = 1; a < argc; ++a) {
    const std::filesystem::path path(argv[a]);
    std::string dataset = path.parent_path().filename().string();
    if (dataset == "data") dataset = path.parent_path().parent_path().filename().string();
    DatasetReport& report = reports[dataset];
    ++report.files;
    const Poses poses = load_motion(path.string()).poses;
    const BodyAnalysis analysis = analyze_body(poses);
    const BodyModel& body = analysis.body;
    const SnapshotTree tree = build_snapshot_tree(poses, analysis);
    const double h = poses.body_height;
    const auto distances = bone_distances(poses, body);

    // Trajectories.
    const Screen space{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
    const auto space_path = [&](int joint, const std::vector<int>& frames) {
      double length = 0;
      for (std::size_t k = 1; k < frames.size(); ++k)
        length += (poses.at(frames[k], joint) - poses.at(frames[k - 1], joint)).norm();
      return length;
    };
    (void)space;
    for (const SnapshotNode& node : tree.nodes) {
      const Snapshot& s = node.snapshot;
      const Screen screen = screen_of(s);
      const std::vector<int> frames = sampled_frames(poses, s.range);
      std::vector<double> paths;
      double most = 0;
      for (int j : body.points) {
        paths.push_back(picture_path(poses, j, frames, screen));
        most = std::max(most, paths.back());
      }
      // The same in space.
      {
        std::vector<double> lengths;
        double most3 = 0;
        for (int j : body.points) {
          lengths.push_back(space_path(j, frames));
          most3 = std::max(most3, lengths.back());
        }
        bool parts3 = false;
        for (int a1 = 0; a1 < body.point_count() && !parts3; ++a1)
          for (int b1 = a1 + 1; b1 < body.point_count() && !parts3; ++b1)
            parts3 = lengths[a1] >= kStillFraction * most3 &&
                     lengths[b1] >= kStillFraction * most3 &&
                     distances[body.points[a1]][body.points[b1]] >= kPartSeparation;
        for (int joint : s.trajectory_joints)
          if (parts3 && space_path(joint, frames) < kStillFraction * most3) ++report.still_space;
      }
      // Do two body parts move more than kStillFraction?
      bool two_parts = false;
      for (int a1 = 0; a1 < body.point_count() && !two_parts; ++a1) {
        if (paths[a1] < kStillFraction * most) continue;
        for (int b1 = a1 + 1; b1 < body.point_count(); ++b1) {
          if (paths[b1] < kStillFraction * most) continue;
          if (distances[body.points[a1]][body.points[b1]] >= kPartSeparation) {
            two_parts = true;
            break;
          }
        }
      }
      for (int joint : s.trajectory_joints) {
        const double moved = picture_path(poses, joint, frames, screen);
        const double share = most > 0 ? moved / most : 1.0;
        ++report.trajectories;
        report.moved_share.push_back(share);
        if (share < kStillFraction) {
          if (two_parts) {
            ++report.still;
            if (worst.size() < 12)
              worst.push_back(path.filename().string() + " frames " +
                              std::to_string(s.range.first) + "-" + std::to_string(s.range.last) +
                              " " + poses.joint_names[joint]);
          } else {
            ++report.still_excused;
          }
        }
      }
    }

    // Two subjects: panels of the default comic where both move, and those
    // that show a trajectory of each.
    if (body.subject_count >= 2) {
      ++report.two_subject_files;
      for (int n : cut_by_threshold(tree, kDefaultComplexityThreshold).nodes) {
        const Snapshot& s = tree.nodes[n].snapshot;
        const std::vector<int> frames = sampled_frames(poses, s.range);
        bool moves[2] = {false, false};
        for (int k = 0; k < body.point_count(); ++k)
          if (body.point_subject[k] < 2 && space_path(body.points[k], frames) > 0.1 * h)
            moves[body.point_subject[k]] = true;
        if (!moves[0] || !moves[1]) continue;
        ++report.both_move;
        if (poses.subject[s.trajectory_joints[0]] != poses.subject[s.trajectory_joints[1]])
          ++report.both_shown;
      }
    }

    // Reading direction.
    {
      const Snapshot& root = tree.nodes[tree.root].snapshot;
      Eigen::Vector3d travel =
          body_centre(poses, body, poses.frame_count - 1) - body_centre(poses, body, 0);
      travel.y() = 0;
      if (travel.norm() >= kTravellingMotion * h) {
        ++report.travelling;
        if (travel.dot(screen_of(root).right) > 0) ++report.root_reads;
        const Cut cut = cut_by_threshold(tree, kDefaultComplexityThreshold);
        int panels = 0, reading = 0;
        for (int n : cut.nodes) {
          const Snapshot& s = tree.nodes[n].snapshot;
          Eigen::Vector3d t =
              body_centre(poses, body, s.range.last) - body_centre(poses, body, s.range.first);
          t.y() = 0;
          if (t.norm() < kTravellingPanel * h) continue;
          ++panels;
          if (t.dot(screen_of(s).right) > 0) ++reading;
        }
        report.travelling_panels += panels;
        report.panels_reading += reading;
        const double share = panels > 0 ? static_cast<double>(reading) / panels : 1.0;
        report.panel_share_per_motion.push_back(share);
        if (share >= 0.8)
          ++report.motions_80;
        else
          worst.push_back(path.filename().string() + ": " + std::to_string(reading) + " of " +
                          std::to_string(panels) + " travelling panels read left to right");
      }
    }

    // Fill.
    for (const Layout& layout : layouts) {
      FillReport& fill = fills[layout.name];
      // Planned as `dyncomic comic` plans: with the floor map's header where
      // one is shown; the fill is of the layout's own content area.
      const bool map =
          shows_floor_map(FloorMapMode::kAuto, layout, poses, body, tree.nodes[tree.root].snapshot);
      if (map) ++fill.with_map;
      const PageGeometry planned =
          map ? geometry_with_floor_map(layout.geometry, layout) : layout.geometry;
      const PageLayout plan = plan_pages(tree, planned, {});
      for (std::size_t p = 0; p + 1 < plan.pages.size(); ++p) {
        fill.default_fill.push_back(page_fill(plan.pages[p], layout.geometry));
        ++fill.default_pages;
      }
      fill.last_fill.push_back(page_fill(plan.pages.back(), layout.geometry));
      PlanRequest fit;
      fit.mode = PlanRequest::Mode::kFit;
      const PageLayout fitted = plan_pages(tree, planned, fit);
      int panels = 0;
      for (const auto& page : fitted.pages)
        for (const auto& row : page.rows) panels += static_cast<int>(row.panels.size());
      if (panels >= 3) {
        for (const auto& page : fitted.pages) {
          fill.fit_fill.push_back(page_fill(page, layout.geometry));
          ++fill.fit_pages;
          if (fill.fit_fill.back() < kMinFill && std::getenv("DYNCOMIC_REPORT_VERBOSE"))
            std::printf("fit %s %s: %d panels, %zu rows, height %.0f pt, fill %.2f, leaves %d\n",
                        layout.name.c_str(), path.filename().string().c_str(), panels,
                        page.rows.size(), fitted.geometry.panel_height, fill.fit_fill.back(),
                        tree.leaf_count());
        }
      }
    }
  }

  std::printf("Trajectories (drawn path / most-moving body point's path, per node)\n");
  for (const auto& [name, r] : reports) {
    std::printf(
        "  %-10s files %3d  trajectories %5d  below %.0f%%: %3d (+%d where one body part moves)  "
        "share p1 %.3f p5 %.3f p10 %.3f median %.3f\n",
        name.c_str(), r.files, r.trajectories, 100 * kStillFraction, r.still, r.still_excused,
        quantile(r.moved_share, 0.01), quantile(r.moved_share, 0.05), quantile(r.moved_share, 0.1),
        quantile(r.moved_share, 0.5));
  }
  for (const auto& [name, r] : reports)
    std::printf("  %-10s measured in space instead of the picture: below %.0f%%: %d\n",
                name.c_str(), 100 * kStillFraction, r.still_space);
  for (const std::string& w : worst) std::printf("    e.g. %s\n", w.c_str());
  for (const auto& [name, r] : reports) {
    if (r.two_subject_files == 0) continue;
    std::printf(
        "Two subjects (%s: %d files): default-comic panels where both move %d, showing a "
        "trajectory of each %d\n",
        name.c_str(), r.two_subject_files, r.both_move, r.both_shown);
  }
  std::printf("Reading direction (motions travelling >= %.0f body height)\n", kTravellingMotion);
  for (const auto& [name, r] : reports) {
    std::printf(
        "  %-10s travelling %3d  root left to right %3d  travelling panels %4d, left to right "
        "%4d (%.0f%%)  motions with >= 80%% of panels %3d\n",
        name.c_str(), r.travelling, r.root_reads, r.travelling_panels, r.panels_reading,
        r.travelling_panels ? 100.0 * r.panels_reading / r.travelling_panels : 100.0, r.motions_80);
  }
  std::printf("Fill (panel area / content area)\n");
  for (const auto& [name, f] : fills) {
    const auto below = [](const std::vector<double>& v) {
      return std::count_if(v.begin(), v.end(), [](double x) { return x < kMinFill; });
    };
    std::printf(
        "  %-17s default, pages but the last: %4d, min %.2f p10 %.2f median %.2f, below %.0f%%: "
        "%ld\n",
        name.c_str(), f.default_pages, quantile(f.default_fill, 0), quantile(f.default_fill, 0.1),
        quantile(f.default_fill, 0.5), 100 * kMinFill, below(f.default_fill));
    std::printf("  %-17s motions with a floor map (auto): %d\n", name.c_str(), f.with_map);
    std::printf("  %-17s default, last (or only) page: min %.2f p10 %.2f median %.2f\n",
                name.c_str(), quantile(f.last_fill, 0), quantile(f.last_fill, 0.1),
                quantile(f.last_fill, 0.5));
    std::printf(
        "  %-17s fit (>= 3 panels): %4d pages, min %.2f p10 %.2f median %.2f, below %.0f%%: %ld\n",
        name.c_str(), f.fit_pages, quantile(f.fit_fill, 0), quantile(f.fit_fill, 0.1),
        quantile(f.fit_fill, 0.5), 100 * kMinFill, below(f.fit_fill));
  }
  return 0;
}
