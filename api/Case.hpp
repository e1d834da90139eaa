// cdprbound as a library: one case (a robot, its pose and an uncertainty box) and the questions
// the command line answers about it, each answer the JSON document the command line prints with
// --json (docs/formats.md). This header is what an installed cdprbound offers
// (find_package(cdprbound), target cdprbound::cdprbound); it includes nothing of the rest.
//
// Units are the case file's: metres, radians, newtons, pascals, kilograms; pose errors are in the
// world frame, from the nominal pose. Every call throws std::invalid_argument for bad input (the
// message is the command line's one line, naming the file or the option and the problem) and
// std::runtime_error when a computation cannot be completed. An extremum a backend or the proof
// could not complete is said so in the document ("status", "certified", "reason"), never as a
// plausible number.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

namespace cdpr {

using Json = nlohmann::ordered_json;

class Case {
 public:
  // A case file (data/cases/*.json); the nominal solution (inverse kinematics) is found here.
  static Case load(const std::string& file);
  // A case written as the JSON object of a case file; its "robot" path is relative to `directory`.
  static Case fromJson(const Json& document, const std::string& directory = ".");

  const std::string& name() const;

  // `ik`: the nominal pose, rest lengths, forces and tensions.
  Json ik() const;
  // `dk --at`: the pose on the robot's branch at other parameters. Keys: the kinds of --at (E, L0,
  // platform_mass, external_wrench, winches, attachments, center_of_mass, linear_density,
  // ik_closure), each a number or a list of numbers.
  Json dk(const Json& at = Json::object()) const;
  // `extrema`. Options: backend (default "vertex"), alpha, start ("nominal", "vertex",
  // "random:N"), opt (a list of "key=value" or an object), max_iterations, time_limit [s].
  Json extrema(const Json& options = Json::object()) const;
  // `certify`. Options: alpha, tension_alpha, quantities ("pose", "tensions" or a list of both),
  // max_boxes, cover_boxes, cover_time_limit [s], time_limit [s].
  Json certify(const Json& options = Json::object()) const;
  // `compare`. Options: backends (a list; default every one but the reference), quantities, and
  // the run options of extrema.
  Json compare(const Json& options = Json::object()) const;

  struct Loaded;  // the case and its nominal solution, shared by copies

 private:
  explicit Case(std::shared_ptr<const Loaded> loaded);
  std::shared_ptr<const Loaded> loaded_;
};

// `bench`: every case of a suite file through the backends against the certified answer; writes
// the files of `bench` in options.out (default "bench-out") and returns the results document.
// Options: backends, out, resume, and the run options of extrema.
Json bench(const std::string& suiteFile, const Json& options = Json::object());

// `backends`: every backend of the registry, [{"name", "description", "certified", "global",
// "derivatives", "pose_only", "available"}].
Json backends();

}  // namespace cdpr
