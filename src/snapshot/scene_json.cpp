#include "dyncomic/snapshot/scene_json.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "dyncomic/common/error.h"

namespace dyncomic {
namespace {

using Json = nlohmann::ordered_json;

// Picture coordinates are whole numbers (scene2d.h): written as integers.
std::int64_t whole(double value) { return static_cast<std::int64_t>(std::llround(value)); }

Json point(const Eigen::Vector2d& p) { return Json::array({whole(p.x()), whole(p.y())}); }

BodySide side_of_number(int number) {
  switch (number) {
    case 1:
      return BodySide::kLeft;
    case 2:
      return BodySide::kRight;
    default:
      return BodySide::kCentre;
  }
}

Eigen::Vector2d read_point(const nlohmann::json& j, std::size_t offset = 0) {
  return {j.at(offset).get<double>(), j.at(offset + 1).get<double>()};
}

}  // namespace

int side_number(BodySide side) {
  switch (side) {
    case BodySide::kLeft:
      return 1;
    case BodySide::kRight:
      return 2;
    case BodySide::kCentre:
      return 0;
  }
  return 0;
}

Json scene_json(const Scene2D& scene, std::span<const std::string> joint_names) {
  Json json;
  json["size"] = point(scene.size);
  json["floor"] = scene.floor_y ? Json(whole(*scene.floor_y)) : Json(nullptr);
  Json subjects = Json::array();
  for (const Scene2D::Subject& subject : scene.subjects) {
    Json s;
    s["travel"] = point(subject.travel);
    Json poses = Json::array();
    for (const Scene2D::KeyPose& pose : subject.key_poses) {
      Json p;
      p["frame"] = pose.frame;
      p["ghost"] = pose.ghost;
      Json bones = Json::array();
      for (const Scene2D::Bone& b : pose.bones) {
        bones.push_back({whole(b.from.x()), whole(b.from.y()), whole(b.to.x()), whole(b.to.y()),
                         whole(b.depth), side_number(b.side)});
      }
      p["bones"] = std::move(bones);
      if (pose.head) {
        p["head"] = {whole(pose.head->centre.x()), whole(pose.head->centre.y()),
                     whole(pose.head->radius)};
        p["nose"] = point(pose.head->nose);
      } else {
        p["head"] = nullptr;
        p["nose"] = nullptr;
      }
      poses.push_back(std::move(p));
    }
    s["key_poses"] = std::move(poses);
    Json trajectories = Json::array();
    for (const Scene2D::Trajectory& t : subject.trajectories) {
      Json line;
      const bool named = t.joint >= 0 && t.joint < static_cast<int>(joint_names.size());
      line["joint"] = named ? Json(joint_names[t.joint]) : Json(nullptr);
      line["arrow"] = t.arrow;
      Json points = Json::array();
      for (std::size_t k = 0; k < t.points.size(); ++k)
        points.push_back({whole(t.points[k].x()), whole(t.points[k].y()), t.frames[k]});
      line["points"] = std::move(points);
      trajectories.push_back(std::move(line));
    }
    s["trajectories"] = std::move(trajectories);
    subjects.push_back(std::move(s));
  }
  json["subjects"] = std::move(subjects);
  return json;
}

Scene2D scene_from_json(const nlohmann::json& json, std::span<const std::string> joint_names) {
  try {
    Scene2D scene;
    scene.size = read_point(json.at("size"));
    if (!json.at("floor").is_null()) scene.floor_y = json.at("floor").get<double>();
    for (const auto& s : json.at("subjects")) {
      Scene2D::Subject subject;
      subject.travel = read_point(s.at("travel"));
      for (const auto& p : s.at("key_poses")) {
        Scene2D::KeyPose pose;
        pose.frame = p.at("frame").get<int>();
        pose.ghost = p.at("ghost").get<int>();
        for (const auto& b : p.at("bones")) {
          pose.bones.push_back({read_point(b, 0), read_point(b, 2), b.at(4).get<double>(),
                                side_of_number(b.at(5).get<int>())});
        }
        if (!p.at("head").is_null()) {
          const auto& h = p.at("head");
          pose.head = Scene2D::Head{read_point(h), h.at(2).get<double>(), read_point(p.at("nose"))};
        }
        subject.key_poses.push_back(std::move(pose));
      }
      for (const auto& t : s.at("trajectories")) {
        Scene2D::Trajectory line;
        line.joint = -1;
        if (!t.at("joint").is_null()) {
          const auto name = t.at("joint").get<std::string>();
          const auto it = std::find(joint_names.begin(), joint_names.end(), name);
          if (it != joint_names.end()) line.joint = static_cast<int>(it - joint_names.begin());
        }
        line.arrow = t.at("arrow").get<bool>();
        for (const auto& q : t.at("points")) {
          line.points.push_back(read_point(q));
          line.frames.push_back(q.at(2).get<int>());
        }
        subject.trajectories.push_back(std::move(line));
      }
      scene.subjects.push_back(std::move(subject));
    }
    return scene;
  } catch (const nlohmann::json::exception& e) {
    throw RequestError("scene",
                       std::string("not a scene as docs/scene-format.md describes: ") + e.what());
  }
}

}  // namespace dyncomic
