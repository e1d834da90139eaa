#include "api/Case.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "api/Operations.hpp"
#include "arena/ComparisonJson.hpp"
#include "io/CaseFile.hpp"
#include "io/CertificationJson.hpp"
#include "io/JsonNode.hpp"
#include "io/ResultJson.hpp"
#include "problem/InputError.hpp"
#include "solvers/registry/Registry.hpp"

namespace cdpr {

struct Case::Loaded {
  LoadedCase value;
};

namespace {

// The library's callers catch standard exceptions: bad input becomes std::invalid_argument with
// the command line's message; ModelError is a std::runtime_error already.
template <class Call>
auto translated(Call&& call) -> decltype(call()) {
  try {
    return call();
  } catch (const InputError& e) {
    throw std::invalid_argument(e.what());
  }
}

std::string numberText(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

// A string, or a list of strings joined by commas (the command line's form).
std::string commaText(const JsonNode& node) {
  if (!node.isArray()) return node.string();
  std::string text;
  for (std::size_t k = 0; k < node.size(1); ++k) text += (k ? "," : "") + node[k].string();
  return text;
}

// A count of boxes: a whole positive number (the budgets' own limits are checked later).
long boxCount(const JsonNode& node) {
  const double x = node.positive();
  if (x != std::floor(x) || x > 1e12) node.fail("must be a whole number from 1 to 1e12");
  return static_cast<long>(x);
}

// start, opt, max_iterations, time_limit: the run options of the optimisation backends.
RunOptions runOptionsOf(const JsonNode& options) {
  RunOptions run;
  if (auto v = options.find("start")) run.start = v->string();
  if (auto v = options.find("max_iterations")) run.maxIterations = v->integer(1, 1 << 30);
  if (auto v = options.find("time_limit")) run.seconds = v->positive();
  if (auto v = options.find("opt")) {
    if (v->isObject()) {
      for (const auto& item : v->raw().items())
        run.opts.push_back(
            item.key() + "=" +
            (item.value().is_string() ? item.value().get<std::string>() : item.value().dump()));
    } else {
      for (std::size_t k = 0; k < v->size(); ++k) run.opts.push_back((*v)[k].string());
    }
  }
  return run;
}

// The numbers of a value of dk's "at", nested lists flattened (the points of winches, ...).
void appendNumbers(const JsonNode& node, std::string& text) {
  if (!node.isArray()) {
    text += (text.back() == '=' ? "" : ",") + numberText(node.number());
    return;
  }
  for (std::size_t k = 0; k < node.size(1); ++k) appendNumbers(node[k], text);
}

// The keys an options object may hold: a call's own and the run options.
std::vector<std::string> withRunOptions(std::vector<std::string> keys) {
  for (const char* k : {"start", "opt", "max_iterations", "time_limit"}) keys.push_back(k);
  return keys;
}

}  // namespace

Case::Case(std::shared_ptr<const Loaded> loaded) : loaded_(std::move(loaded)) {}

Case Case::load(const std::string& file) {
  return translated(
      [&] { return Case(std::make_shared<const Loaded>(Loaded{loadedCase(loadCase(file))})); });
}

Case Case::fromJson(const Json& document, const std::string& directory) {
  return translated([&] {
    // Messages name the case as "from_json", its robot path taken from `directory`.
    const std::string file = (std::filesystem::path(directory) / "from_json").string();
    return Case(std::make_shared<const Loaded>(
        Loaded{loadedCase(readCase(JsonNode(document, file), "from_json"))}));
  });
}

const std::string& Case::name() const { return loaded_->value.definition.name; }

Json Case::ik() const {
  return translated([&] { return inverseKinematicsJson(loaded_->value); });
}

Json Case::dk(const Json& at) const {
  return translated([&] {
    const JsonNode node(at, "dk");
    node.requireObject();
    std::vector<std::string> specs;
    for (const auto& item : at.items()) {
      std::string spec = item.key() + "=";
      appendNumbers(JsonNode(item.value(), "dk", item.key()), spec);
      specs.push_back(spec);
    }
    return directKinematicsJson(loaded_->value, directKinematicsAt(loaded_->value, specs));
  });
}

Json Case::extrema(const Json& options) const {
  return translated([&] {
    const JsonNode node(options, "extrema");
    node.allowOnly(withRunOptions({"backend", "alpha"}));
    ExtremaRequest request;
    if (auto v = node.find("backend")) request.backend = v->string();
    if (auto v = node.find("alpha")) request.alpha = v->number();
    request.run = runOptionsOf(node);
    checkExtremaRequest(request);
    const ExtremaProblem problem = problemWithAlpha(loaded_->value, request.alpha, "--alpha");
    return extremaJson(name(), problem, extremaOf(problem, request));
  });
}

Json Case::certify(const Json& options) const {
  return translated([&] {
    const JsonNode node(options, "certify");
    node.allowOnly({"alpha", "tension_alpha", "quantities", "max_boxes", "cover_boxes",
                    "cover_time_limit", "time_limit"});
    CertifyRequest request;
    if (auto v = node.find("alpha")) request.alpha = v->number();
    if (auto v = node.find("tension_alpha")) request.tensionAlpha = v->number();
    if (auto v = node.find("quantities")) request.quantities = commaText(*v);
    if (auto v = node.find("max_boxes")) request.maxBoxes = boxCount(*v);
    if (auto v = node.find("cover_boxes")) request.coverBoxes = boxCount(*v);
    if (auto v = node.find("cover_time_limit")) request.coverSeconds = v->positive();
    if (auto v = node.find("time_limit")) request.seconds = v->positive();
    checkCertifyRequest(request);
    const ExtremaProblem problem = problemWithAlpha(loaded_->value, request.alpha, "--alpha");
    const ExtremaAnswer answer = certificationOf(problem, request);
    return certificationJson(name(), problem, *answer.certification);
  });
}

Json Case::compare(const Json& options) const {
  return translated([&] {
    const JsonNode node(options, "compare");
    node.allowOnly(withRunOptions({"backends", "quantities"}));
    CompareRequest request;
    if (auto v = node.find("backends")) request.backends = commaText(*v);
    if (auto v = node.find("quantities")) request.quantities = commaText(*v);
    request.run = runOptionsOf(node);
    const ExtremaProblem& problem = loaded_->value.problem;
    return comparisonJson(name(), problem, compareBackends(problem, comparisonRequest(request)));
  });
}

Json bench(const std::string& suiteFile, const Json& options) {
  return translated([&] {
    const JsonNode node(options, "bench");
    node.allowOnly(withRunOptions({"backends", "out", "resume"}));
    BenchRequest request;
    request.suiteFile = suiteFile;
    if (auto v = node.find("backends")) request.backends = commaText(*v);
    if (auto v = node.find("out")) request.out = v->string();
    if (auto v = node.find("resume")) {
      if (!v->raw().is_boolean()) v->fail("expected true or false");
      request.resume = v->raw().get<bool>();
    }
    request.run = runOptionsOf(node);
    return Json(JsonNode::parseFile(benchOf(request).resultsFile));
  });
}

Json backends() {
  Json list = Json::array();
  for (const Solver* b : allSolvers()) {
    const Capabilities& c = b->capabilities();
    list.push_back({{"name", b->name()},
                    {"description", b->description()},
                    {"certified", c.certified},
                    {"global", c.global},
                    {"derivatives", c.derivatives},
                    {"pose_only", c.poseOnly},
                    {"available", b->available()}});
  }
  return list;
}

}  // namespace cdpr
