// Importers for the public orienteering benchmarks (data/benchmarks/README.md,
// optw_toptw/TOPTW_format.txt, top_chao/TOP_format.txt).
#include "instances/import.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

#include "instances/text_lines.hpp"
#include "model/error.hpp"
#include "model/message_text.hpp"

namespace teamtask::instances {
namespace {

using detail::TextLine;

[[noreturn]] void fail(const std::string& file, int line, const std::string& expected) {
  throw InputError(file + ": line " + std::to_string(line) + ": expected " + expected);
}

double number_at(const std::string& file, const TextLine& line, std::size_t k,
                 const std::string& what) {
  bool ok = false;
  const double v = detail::parse_number(line.tokens[k], ok);
  if (!ok) fail(file, line.number, what + " as a number, got " + quoted_for_message(line.tokens[k]));
  return v;
}

int count_at(const std::string& file, const TextLine& line, std::size_t k,
             const std::string& what) {
  bool ok = false;
  const int v = detail::parse_count(line.tokens[k], ok);
  if (!ok) {
    fail(file, line.number, what + " as a non-negative integer, got " + quoted_for_message(line.tokens[k]));
  }
  return v;
}

void require_vehicles(const std::string& file, int vehicles) {
  if (vehicles < 1) {
    throw InputError(file + ": expected a number of vehicles >= 1, got " +
                     std::to_string(vehicles));
  }
}

std::string instance_name(const std::string& file, int vehicles) {
  std::string name = detail::file_stem(file);
  if (vehicles > 1) name += "-m" + std::to_string(vehicles);
  return name;
}

// `vehicles` identical agents of type "vehicle" at the depot (docs/spec.md §6 import).
std::vector<Agent> vehicles_at(const Point& depot, double avail, double tmax, int vehicles) {
  std::vector<Agent> agents;
  for (int k = 0; k < vehicles; ++k) {
    agents.push_back(Agent{.id = k, .type = "vehicle", .avail = avail, .start = depot,
                           .velocity = 1.0, .fuel = 0.0, .return_by = tmax,
                           .return_to = std::nullopt});
  }
  return agents;
}

Problem build(const std::string& file, Problem::Data data) {
  try {
    return Problem(std::move(data));
  } catch (const ModelError& e) {
    throw InputError(file + ": " + e.path() + ": " + e.what());
  }
}

// Cordeau-based OPTW/TOPTW files (pr01-pr20) keep 2 decimals; the
// Solomon-based ones (c*, r*, rc*, 50_*) keep 1 (TOPTW_format.txt, remarks).
int toptw_decimals(const std::string& file) {
  std::string stem = detail::file_stem(file);
  std::transform(stem.begin(), stem.end(), stem.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return stem.rfind("pr", 0) == 0 ? 2 : 1;
}

/// One parsed TOPTW vertex line `i x y d S f a list O C`.
struct Vertex {
  Point pos;
  double duration = 0.0;
  double profit = 0.0;
  double open = 0.0;
  double close = 0.0;
};

Vertex parse_vertex(const std::string& file, const TextLine& line, int expected_index) {
  const std::string layout = "a vertex line `i x y d S f a list O C`";
  const std::size_t n = line.tokens.size();
  if (n < 9) fail(file, line.number, layout + " (at least 9 numbers), got " + std::to_string(n));
  const int a = count_at(file, line, 6, "the list length a (7th field)");
  if (n != 9 + static_cast<std::size_t>(a)) {
    fail(file, line.number,
         layout + " with a = " + std::to_string(a) + " list entries, i.e. " +
             std::to_string(9 + a) + " numbers, got " + std::to_string(n));
  }
  for (std::size_t k = 0; k < n; ++k) number_at(file, line, k, "field " + std::to_string(k + 1));
  const int index = count_at(file, line, 0, "the vertex number i");
  if (index != expected_index) {
    fail(file, line.number, "vertex number " + std::to_string(expected_index) + ", got " +
                                std::to_string(index));
  }
  Vertex v;
  v.pos = Point{.x = number_at(file, line, 1, "x"), .y = number_at(file, line, 2, "y"), .z = 0.0};
  v.duration = number_at(file, line, 3, "the service duration d");
  v.profit = number_at(file, line, 4, "the profit S");
  v.open = number_at(file, line, n - 2, "the opening time O");
  v.close = number_at(file, line, n - 1, "the closing time C");
  if (v.duration < 0.0) fail(file, line.number, "a service duration d >= 0");
  if (v.profit < 0.0) fail(file, line.number, "a profit S >= 0");
  if (v.open > v.close) fail(file, line.number, "an opening time O <= the closing time C");
  return v;
}

}  // namespace

Problem import_toptw(const std::string& file, int vehicles) {
  require_vehicles(file, vehicles);
  const std::vector<TextLine> lines = detail::read_lines(file);
  if (lines.empty()) fail(file, 1, "the header line `k v N t`, but the file is empty");

  // Header: every line before the first vertex line (a vertex line has >= 9
  // fields). Its fields are `k v N t` and `D Q` with D sometimes missing; one
  // public file (c204) splits them across the two lines differently, so the
  // fields are counted, not the lines.
  std::size_t first_vertex = 0;
  std::vector<std::string> header;
  while (first_vertex < lines.size() && lines[first_vertex].tokens.size() < 9) {
    for (std::size_t k = 0; k < lines[first_vertex].tokens.size(); ++k) {
      number_at(file, lines[first_vertex], k, "a header field");
      header.push_back(lines[first_vertex].tokens[k]);
    }
    ++first_vertex;
  }
  const int header_line = lines.front().number;
  if (header.size() < 5 || header.size() > 6) {
    fail(file, header_line, "the header `k v N t` then `D Q` (D may be missing): 5 or 6 numbers, "
                            "got " + std::to_string(header.size()));
  }
  bool ok = false;
  const int customers = detail::parse_count(header[2], ok);
  if (!ok) fail(file, header_line, "N (3rd header field) as a non-negative integer");

  const std::size_t vertex_lines = lines.size() - first_vertex;
  const std::size_t wanted = static_cast<std::size_t>(customers) + 1;
  if (vertex_lines < wanted) {
    fail(file, lines.back().number,
         std::to_string(wanted) + " vertex lines (the depot and N = " +
             std::to_string(customers) + " customers), but the file ends after " +
             std::to_string(vertex_lines));
  }
  if (vertex_lines > wanted) {
    fail(file, lines[first_vertex + wanted].number,
         "the end of the file after " + std::to_string(wanted) + " vertex lines (N = " +
             std::to_string(customers) + " in the header)");
  }

  const Vertex depot = parse_vertex(file, lines[first_vertex], 0);
  Problem::Data data;
  data.name = instance_name(file, vehicles);
  for (int i = 1; i <= customers; ++i) {
    const Vertex v = parse_vertex(file, lines[first_vertex + static_cast<std::size_t>(i)], i);
    data.tasks.push_back(Task{.id = i, .type = "customer", .value = v.profit, .start = v.open,
                              .end = v.close, .duration = v.duration, .pos = v.pos,
                              .discount = 0.0, .vel = std::nullopt});
  }
  data.max_bundle = std::max(1, customers);
  data.fuel_model = FuelModel::constant;
  data.agents = vehicles_at(depot.pos, depot.open, depot.close, vehicles);
  data.distance = DistanceRule{.round = Rounding::floor, .decimals = toptw_decimals(file)};
  data.extensions["x-source"] = "{\"format\":\"toptw\",\"file\":" +
                                detail::json_string(detail::file_stem(file)) +
                                ",\"vehicles\":" + std::to_string(vehicles) + "}";
  return build(file, std::move(data));
}

Problem import_top(const std::string& file, int vehicles) {
  if (vehicles != kVehiclesFromFile) require_vehicles(file, vehicles);
  const std::vector<TextLine> lines = detail::read_lines(file);
  const char* keys[] = {"n", "m", "tmax"};
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string layout = "the header line `" + std::string(keys[k]) + " <number>`";
    if (k >= lines.size()) fail(file, lines.empty() ? 1 : lines.back().number + 1, layout);
    const TextLine& line = lines[k];
    if (line.tokens.size() != 2 || line.tokens[0] != keys[k]) fail(file, line.number, layout);
  }
  const int points = count_at(file, lines[0], 1, "the number of vertices N");
  const int paths = count_at(file, lines[1], 1, "the number of paths P");
  const double tmax = number_at(file, lines[2], 1, "the time budget Tmax");
  if (points < 2) fail(file, lines[0].number, "N >= 2 (a start and an end point)");
  if (tmax < 0.0) fail(file, lines[2].number, "a time budget Tmax >= 0");

  const std::size_t wanted = static_cast<std::size_t>(points);
  if (lines.size() - 3 < wanted) {
    fail(file, lines.back().number,
         std::to_string(wanted) + " point lines `x y S` (N in line " +
             std::to_string(lines[0].number) + "), but the file ends after " +
             std::to_string(lines.size() - 3));
  }
  if (lines.size() - 3 > wanted) {
    fail(file, lines[3 + wanted].number,
         "the end of the file after " + std::to_string(wanted) + " point lines");
  }
  std::vector<std::pair<Point, double>> pts;
  for (std::size_t k = 0; k < wanted; ++k) {
    const TextLine& line = lines[3 + k];
    if (line.tokens.size() != 3) {
      fail(file, line.number, "a point line `x y S` (3 numbers), got " +
                                  std::to_string(line.tokens.size()) + " fields");
    }
    const Point p{.x = number_at(file, line, 0, "x"), .y = number_at(file, line, 1, "y"),
                  .z = 0.0};
    const double score = number_at(file, line, 2, "the score S");
    if (score < 0.0) fail(file, line.number, "a score S >= 0");
    pts.emplace_back(p, score);
  }

  if (vehicles == kVehiclesFromFile) {
    if (paths < 1 || paths > points) {
      fail(file, lines[1].number, "1 <= P <= N = " + std::to_string(points) +
                                      " paths (more paths than points serve nothing), or give --vehicles");
    }
    vehicles = paths;
  }

  Problem::Data data;
  data.name = instance_name(file, vehicles);
  for (int k = 1; k + 1 < points; ++k) {
    const auto& [pos, score] = pts[static_cast<std::size_t>(k)];
    data.tasks.push_back(Task{.id = k, .type = "customer", .value = score, .start = 0.0,
                              .end = tmax, .duration = 0.0, .pos = pos, .discount = 0.0,
                              .vel = std::nullopt});
  }
  data.max_bundle = std::max(1, points - 2);
  data.fuel_model = FuelModel::constant;
  data.agents = vehicles_at(pts.front().first, 0.0, tmax, vehicles);
  for (Agent& a : data.agents) a.return_to = pts.back().first;
  data.distance = DistanceRule{.round = Rounding::none, .decimals = 0};
  data.extensions["x-source"] = "{\"format\":\"top\",\"file\":" +
                                detail::json_string(detail::file_stem(file)) +
                                ",\"vehicles\":" + std::to_string(vehicles) +
                                ",\"paths_in_file\":" + std::to_string(paths) + "}";
  return build(file, std::move(data));
}

}  // namespace teamtask::instances
