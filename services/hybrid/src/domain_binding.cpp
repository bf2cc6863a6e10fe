// DomainBinding: derives bodies and position meanings from the interface predicates and the scene.
#include "asymov/hybrid/domain_binding.h"

#include <set>

namespace asymov::hybrid {

std::string_view positionKindName(PositionKind kind) {
  switch (kind) {
    case PositionKind::kInitial:
      return "initial";
    case PositionKind::kInRegion:
      return "in-region";
    case PositionKind::kGraspApproach:
      return "grasp-approach";
    case PositionKind::kAfterRelease:
      return "after-release";
    case PositionKind::kAfterGrasp:
      return "after-grasp";
    case PositionKind::kRelease:
      return "release";
    case PositionKind::kPlaced:
      return "placed";
  }
  return "?";
}

namespace {

struct InterfaceFacts {
  std::vector<std::array<std::string, 3>> compose;
  std::map<std::string, std::pair<std::string, std::string>> belongs;  // position -> (body, type)
  std::map<std::string, std::vector<std::string>> specific;            // position -> pos-types
  std::set<std::pair<std::string, std::string>> connection;
};

InterfaceFacts collect(const symbolic::GroundTask& task, const std::string& file, Diagnostics& diag) {
  InterfaceFacts f;
  for (const auto& fact : task.staticFacts()) {
    const auto& a = fact.args;
    if (fact.predicate == "compose" && a.size() == 3) {
      f.compose.push_back({a[0], a[1], a[2]});
    } else if (fact.predicate == "belongs-to" && a.size() == 3) {
      auto [it, fresh] = f.belongs.emplace(a[0], std::make_pair(a[1], a[2]));
      if (!fresh && it->second != std::make_pair(a[1], a[2])) {
        diag.error(file, 0, 0,
                   "position '" + a[0] + "' belongs to two roadmaps (" + it->second.first + " " +
                       it->second.second + " and " + a[1] + " " + a[2] + ")");
      }
    } else if (fact.predicate == "is-specific-pos" && a.size() == 2) {
      f.specific[a[0]].push_back(a[1]);
    } else if (fact.predicate == "connection" && a.size() == 2) {
      f.connection.insert({a[0], a[1]});
    }
  }
  return f;
}

}  // namespace

StatusOr<std::shared_ptr<const DomainBinding>> DomainBinding::create(const symbolic::GroundTask& task,
                                                                     const geometry::Scene& scene,
                                                                     const geometry::CollisionWorld& world,
                                                                     const std::string& problem_file,
                                                                     Diagnostics& diag) {
  const std::size_t errors_before = diag.size();
  auto binding = std::make_shared<DomainBinding>();
  InterfaceFacts f = collect(task, problem_file, diag);
  const std::string scene_file = scene.file.empty() ? "<scene>" : scene.file;
  auto mismatch = [&](const std::string& what) {
    diag.error(problem_file, 0, 0, what + " (scene " + scene_file + ")");
  };

  // Bodies: composed robots first (compose facts), then robots and objects named in belongs-to / on.
  for (const auto& c : f.compose) {
    SymbolicBody b;
    b.name = c[2];
    b.kind = SymbolicBody::Kind::kComposed;
    b.robot = c[0];
    b.object = c[1];
    b.grasp = scene.grasp(c[0], c[1]);
    b.body = world.composedBody(c[0], c[1]);
    if (b.grasp == nullptr || b.body == geometry::kNoBody) {
      mismatch("(compose " + c[0] + " " + c[1] + " " + c[2] + "): the scene has no grasp of object '" + c[1] +
               "' by robot '" + c[0] + "'");
      continue;
    }
    binding->bodies_[b.name] = b;
  }
  std::set<std::string> names;
  for (const auto& [pos, bt] : f.belongs) names.insert(bt.first);
  for (const auto& c : f.compose) {
    names.insert(c[0]);
    names.insert(c[1]);
  }
  for (const auto& fact : task.facts()) {
    if (fact.predicate == binding->on_predicate_ && fact.args.size() == 2) names.insert(fact.args[0]);
  }
  for (const auto& name : names) {
    if (binding->bodies_.count(name)) continue;
    bool composed_name = false;
    for (const auto& c : f.compose) composed_name |= (c[2] == name);
    if (composed_name) continue;  // reported above
    SymbolicBody b;
    b.name = b.robot = b.object = name;
    if (scene.robot(name) != nullptr) {
      b.kind = SymbolicBody::Kind::kRobot;
      b.body = world.robotBody(name);
    } else if (scene.object(name) != nullptr) {
      b.kind = SymbolicBody::Kind::kObject;
      b.body = world.objectBody(name);
    } else {
      mismatch("robot '" + name + "' has no robot or object of that name in the scene");
      continue;
    }
    binding->bodies_[name] = b;
  }

  // Positions.
  auto belongsTo = [&](const std::string& pos) -> const SymbolicBody* {
    auto it = f.belongs.find(pos);
    if (it == f.belongs.end()) return nullptr;
    return binding->body(it->second.first);
  };
  for (const auto& [pos, bt] : f.belongs) {
    const SymbolicBody* body = binding->body(bt.first);
    if (body == nullptr) continue;  // reported with the bodies
    PositionMeaning m;
    m.name = pos;
    m.body = bt.first;
    m.roadmap_type = bt.second;
    std::string region;
    bool initial = false;
    for (const auto& t : f.specific[pos]) {
      if (t == "init" || t == "initial") {
        initial = true;
      } else if (scene.region(t) != nullptr) {
        region = t;
      } else {
        mismatch("(is-specific-pos " + pos + " " + t + "): '" + t +
                 "' is neither init nor a region of the scene");
      }
    }
    bool known = true;
    if (initial) {
      m.kind = PositionKind::kInitial;
    } else if (body->kind == SymbolicBody::Kind::kObject) {
      m.kind = PositionKind::kPlaced;
      m.region = region;
    } else if (body->kind == SymbolicBody::Kind::kRobot) {
      known = false;
      if (!region.empty()) {
        m.kind = PositionKind::kInRegion;
        m.region = region;
        known = true;
      }
      for (const auto& [a, b] : f.connection) {
        if (known) break;
        const SymbolicBody* other = nullptr;
        if (a == pos && (other = belongsTo(b)) && other->kind == SymbolicBody::Kind::kComposed &&
            other->robot == body->name) {
          m.kind = PositionKind::kGraspApproach;
          m.object = other->object;
          known = true;
        } else if (b == pos && (other = belongsTo(a)) && other->kind == SymbolicBody::Kind::kComposed &&
                   other->robot == body->name) {
          m.kind = PositionKind::kAfterRelease;
          m.object = other->object;
          known = true;
        }
      }
    } else {  // composed
      known = false;
      for (const auto& [a, b] : f.connection) {
        const SymbolicBody* other = nullptr;
        if (b == pos && (other = belongsTo(a)) && other->name == body->robot) {
          m.kind = PositionKind::kAfterGrasp;
          known = true;
          break;
        }
        if (a == pos && (other = belongsTo(b)) && other->name == body->object) {
          m.kind = PositionKind::kRelease;
          m.object = body->object;
          m.region = region;
          if (m.region.empty()) {
            for (const auto& t : f.specific[b]) {
              if (scene.region(t) != nullptr) m.region = t;
            }
          }
          known = true;
          break;
        }
      }
    }
    if (!known) {
      mismatch("position '" + pos + "' of '" + body->name +
               "' has no geometric meaning (no init/region, and no connection to a composed position)");
      continue;
    }
    binding->positions_[pos] = m;
  }
  // Every initial `on` fact must name a known position.
  const auto& init = task.initialState();
  for (std::size_t i = 0; i < task.facts().size(); ++i) {
    const auto& fact = task.facts()[i];
    if (fact.predicate != binding->on_predicate_ || fact.args.size() != 2) continue;
    if (!init.test(static_cast<symbolic::FactId>(i))) continue;
    if (binding->position(fact.args[1]) == nullptr) {
      mismatch("initial fact " + fact.toString() + " names a position without a belongs-to fact");
    }
  }
  if (diag.size() != errors_before) return invalidArgument("the problem does not match the scene");
  return std::shared_ptr<const DomainBinding>(std::move(binding));
}

const SymbolicBody* DomainBinding::body(const std::string& name) const {
  auto it = bodies_.find(name);
  return it == bodies_.end() ? nullptr : &it->second;
}

const PositionMeaning* DomainBinding::position(const std::string& name) const {
  auto it = positions_.find(name);
  return it == positions_.end() ? nullptr : &it->second;
}

}  // namespace asymov::hybrid
