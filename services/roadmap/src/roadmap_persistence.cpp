// Roadmap persistence: a small binary file (magic, version, key, graph, FNV-1a checksum). A file
// whose key differs (other scene geometry, body, roadmap type or settings) is stale; a file whose
// checksum or structure is wrong is corrupt. Neither is ever used.
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "asymov/roadmap/roadmap.h"

namespace asymov::roadmap {
namespace {

constexpr char kMagic[8] = {'A', 'S', 'Y', 'R', 'M', 'A', 'P', '1'};
constexpr std::uint32_t kFormatVersion = 1;

std::uint64_t fnv1a(const char* data, std::size_t n, std::uint64_t h = 0xcbf29ce484222325ULL) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 0x100000001b3ULL;
  }
  return h;
}

template <typename T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

class Reader {
 public:
  Reader(const std::string& data, std::size_t end) : data_(data), end_(end) {}
  template <typename T>
  bool get(T& v) {
    if (pos_ + sizeof(T) > end_) return false;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return true;
  }
  std::size_t remaining() const { return end_ - pos_; }

 private:
  const std::string& data_;
  std::size_t end_;
  std::size_t pos_ = sizeof(kMagic);
};

std::uint64_t hashDouble(std::uint64_t h, double v) {
  return fnv1a(reinterpret_cast<const char*>(&v), sizeof v, h);
}
std::uint64_t hashInt(std::uint64_t h, std::uint64_t v) {
  return fnv1a(reinterpret_cast<const char*>(&v), sizeof v, h);
}

}  // namespace

std::uint64_t Roadmap::persistenceKey() const {
  std::uint64_t h = hashInt(0xcbf29ce484222325ULL, kFormatVersion);
  h = hashInt(h, world_->geometryHash());
  h = hashInt(h, world_->bodyHash(body_));
  h = hashInt(h, static_cast<std::uint64_t>(type_));
  h = hashInt(h, settings_.seed);
  h = hashInt(h, static_cast<std::uint64_t>(settings_.steering));
  h = hashDouble(h, settings_.turning_radius);
  h = hashDouble(h, settings_.resolution);
  h = hashDouble(h, settings_.connection_radius);
  h = hashInt(h, static_cast<std::uint64_t>(settings_.max_neighbours));
  h = hashDouble(h, settings_.cycle_factor);
  h = hashDouble(h, settings_.min_cycle_length);
  h = hashInt(h, static_cast<std::uint64_t>(settings_.max_consecutive_failures));
  return h;
}

Status Roadmap::save(const std::string& path) const {
  std::string out(kMagic, sizeof(kMagic));
  put(out, kFormatVersion);
  put(out, persistenceKey());
  put(out, samples_drawn_);
  put(out, static_cast<std::uint64_t>(nodes_.size()));
  for (const Pose2& p : nodes_) {
    put(out, p.x);
    put(out, p.y);
    put(out, p.yaw);
  }
  put(out, static_cast<std::uint64_t>(edges_.size()));
  for (const Edge& e : edges_) {
    put(out, static_cast<std::int32_t>(e.a));
    put(out, static_cast<std::int32_t>(e.b));
    put(out, e.length);
  }
  put(out, fnv1a(out.data(), out.size()));
  const std::string tmp = path + ".tmp";
  {
    std::ofstream file(tmp, std::ios::binary | std::ios::trunc);
    if (!file) return unavailable("cannot write roadmap file '" + tmp + "'");
    file.write(out.data(), static_cast<std::streamsize>(out.size()));
    if (!file) return unavailable("error writing roadmap file '" + tmp + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    return unavailable("cannot rename '" + tmp + "' to '" + path + "'");
  return Status::ok();
}

StatusOr<std::unique_ptr<Roadmap>> Roadmap::load(const std::string& path,
                                                 std::shared_ptr<const geometry::CollisionWorld> world,
                                                 BodyId body, RoadmapType type, RoadmapSettings settings) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return notFound("cannot read roadmap file '" + path + "'");
  const std::string data((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  auto corrupt = [&](const std::string& what) {
    return Status(StatusCode::kDataLoss, path + ": corrupt roadmap file: " + what);
  };
  if (data.size() < sizeof(kMagic) + sizeof(std::uint64_t) ||
      std::memcmp(data.data(), kMagic, sizeof(kMagic)) != 0)
    return corrupt("not an asymov roadmap (bad magic)");
  const std::size_t body_end = data.size() - sizeof(std::uint64_t);
  std::uint64_t checksum = 0;
  std::memcpy(&checksum, data.data() + body_end, sizeof checksum);
  if (checksum != fnv1a(data.data(), body_end)) return corrupt("checksum mismatch (truncated or modified)");

  auto roadmap = std::make_unique<Roadmap>(std::move(world), body, type, settings);
  Reader in(data, body_end);
  std::uint32_t version = 0;
  std::uint64_t key = 0, samples = 0, n_nodes = 0, n_edges = 0;
  if (!in.get(version)) return corrupt("truncated header");
  if (version != kFormatVersion)
    return failedPrecondition(path + ": stale roadmap file: format version " + std::to_string(version) +
                              ", expected " + std::to_string(kFormatVersion));
  if (!in.get(key) || !in.get(samples) || !in.get(n_nodes)) return corrupt("truncated header");
  if (key != roadmap->persistenceKey())
    return failedPrecondition(path +
                              ": stale roadmap file: built for another scene geometry, body, roadmap type or "
                              "settings (key mismatch)");
  if (n_nodes > in.remaining() / (3 * sizeof(double))) return corrupt("node count exceeds file size");
  for (std::uint64_t i = 0; i < n_nodes; ++i) {
    Pose2 p;
    in.get(p.x);
    in.get(p.y);
    in.get(p.yaw);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw))
      return corrupt("node " + std::to_string(i) + " is not finite");
    if (!roadmap->world_->isStaticValid(body, p))
      return corrupt("node " + std::to_string(i) + " is in collision with the static environment");
    roadmap->insertNode(p);
  }
  if (!in.get(n_edges)) return corrupt("truncated edge count");
  if (n_edges > in.remaining() / (2 * sizeof(std::int32_t) + sizeof(double)))
    return corrupt("edge count exceeds file size");
  for (std::uint64_t i = 0; i < n_edges; ++i) {
    std::int32_t a = 0, b = 0;
    double length = 0;
    in.get(a);
    in.get(b);
    in.get(length);
    if (a < 0 || b < 0 || static_cast<std::uint64_t>(a) >= n_nodes ||
        static_cast<std::uint64_t>(b) >= n_nodes || a == b)
      return corrupt("edge " + std::to_string(i) + " has bad end nodes");
    if (!std::isfinite(length) || length < 0 || length > 1e9)
      return corrupt("edge " + std::to_string(i) + " has a bad length");
    roadmap->insertEdge(a, b, length);
  }
  if (in.remaining() != 0) return corrupt("trailing bytes");
  // Continue the sample sequence where the saved roadmap stopped (reproducible growth after a restart).
  for (std::uint64_t i = 0; i < samples; ++i) roadmap->sample();
  return roadmap;
}

}  // namespace asymov::roadmap
