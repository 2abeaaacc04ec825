// The checks of the collision_world conformance suite (collision_world_suite.hpp), one function
// each, taking the implementation and returning an AssertionResult, for tests of their own.
#pragma once

#include <limits>
#include <set>

#include "manip/collision_world.hpp"
#include "manip/testing/setup.hpp"

namespace manip::testing {

inline ::testing::AssertionResult checkFreeWhenEmpty(const CollisionWorld& world,
                                                     const ArmModel& arm) {
  return guarded(
      [&] { return collidesAs(world, homeConfiguration(arm), false, "the empty world at home"); });
}

inline ::testing::AssertionResult checkObjectOnLinks(CollisionWorld& world, const ArmModel& arm) {
  return guarded([&]() -> ::testing::AssertionResult {
    const JointVector home = homeConfiguration(arm);
    const std::vector<int> links = linksWithBodies(arm);
    if (links.empty()) return ::testing::AssertionFailure() << "the arm has no collision bodies";
    world.addObject(objectOnLink(arm, "probe", links.back(), home));
    const PlanarPose away = farAway(arm);
    for (int link : links) {
      const ObjectSpec on = objectOnLink(arm, "probe", link, home);
      world.moveObject("probe", on.pose);
      const std::string where = "an object on link '" + arm.links()[link].name + "'";
      MANIP_CONFORMANCE_REQUIRE(collidesAs(world, home, true, where));
      if (!names(*world.explain(home), "object:probe"))
        return ::testing::AssertionFailure()
               << where
               << ": explain does not name object:probe: " << world.explain(home)->describe();
      if (!samePose(world.objectPose("probe", home), on.pose))
        return ::testing::AssertionFailure() << "objectPose is not where the object was moved";
      world.moveObject("probe", away);
      MANIP_CONFORMANCE_REQUIRE(collidesAs(world, home, false, where + ", moved out of reach"));
    }
    world.moveObject("probe", objectOnLink(arm, "probe", links.back(), home).pose);
    world.removeObject("probe");
    MANIP_CONFORMANCE_REQUIRE(collidesAs(world, home, false, "the object on the arm, removed"));
    MANIP_CONFORMANCE_REQUIRE(
        throwsError("moveObject of a removed object", [&] { world.moveObject("probe", away); }));
    MANIP_CONFORMANCE_REQUIRE(
        throwsError("objectPose of a removed object", [&] { world.objectPose("probe", home); }));
    world.addObject(objectOnLink(arm, "probe", links.back(), home));  // the name is free again
    return collidesAs(world, home, true, "an object added again under a removed name");
  });
}

inline ::testing::AssertionResult checkPaddingInflates(CollisionWorld& world, const ArmModel& arm) {
  return guarded([&]() -> ::testing::AssertionResult {
    const JointVector home = homeConfiguration(arm);
    std::vector<int> links = linksWithBodies(arm);
    if (!links.empty() && links.front() == 0) links.erase(links.begin());
    if (links.empty()) return ::testing::AssertionFailure() << "no moving link has bodies";
    // Sideways off the first moving link's body, to just beyond where it stops touching.
    std::vector<Eigen::Isometry3d> frames;
    arm.linkFrames(home, frames);
    const int link = links.front();
    const Eigen::Vector2d side = frames[link].linear().col(1).head<2>().normalized();
    const ObjectSpec probe = objectOnLink(arm, "probe", link, home);
    auto at = [&](double s) {
      return PlanarPose{probe.pose.x + s * side.x(), probe.pose.y + s * side.y(), 0.0};
    };
    world.addObject(probe);
    MANIP_CONFORMANCE_REQUIRE(collidesAs(world, home, true, "an object on a link"));
    double inside = 0.0, outside = 0.02;
    for (; outside < 1.0; outside *= 2) {
      world.moveObject("probe", at(outside));
      if (!world.inCollision(home)) break;
      inside = outside;
    }
    if (outside >= 1.0) return ::testing::AssertionFailure() << "the object never came free";
    for (int k = 0; k < 30; ++k) {
      const double middle = (inside + outside) / 2;
      world.moveObject("probe", at(middle));
      (world.inCollision(home) ? inside : outside) = middle;
    }
    world.moveObject("probe", at(outside + 0.003));
    MANIP_CONFORMANCE_REQUIRE(collidesAs(world, home, false, "an object 3 mm off a link"));
    ObjectSpec padded = probe;
    padded.name = "padded";
    padded.pose = at(outside + 0.003);
    padded.padding = 0.006;
    world.removeObject("probe");
    world.addObject(padded);
    return collidesAs(world, home, true, "the object 3 mm off a link, padded by 6 mm");
  });
}

inline ::testing::AssertionResult checkExplainAgrees(CollisionWorld& world, const ArmModel& arm,
                                                     int samples = 300, unsigned seed = 1) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    const JointVector home = homeConfiguration(arm);
    const std::vector<int> links = linksWithBodies(arm);
    if (links.empty()) return ::testing::AssertionFailure() << "the arm has no collision bodies";
    // Objects on the arm at a few configurations, none of them on the arm at home.
    std::vector<JointVector> placed;
    std::set<std::string> bodies;
    for (const LinkInfo& link : arm.links()) bodies.insert(link.name);
    for (int tries = 0; tries < 100 && placed.size() < 3; ++tries) {
      const JointVector q = randomConfiguration(arm, rng);
      const std::string name = "piece" + std::to_string(placed.size());
      ObjectSpec piece = objectOnLink(arm, name, links.back(), q, 0.02);
      if (placed.size() == 1) piece.shape = Shape::box({0.03, 0.05, piece.shape.height});
      world.addObject(piece);
      if (world.inCollision(home)) {
        world.removeObject(name);
        continue;
      }
      placed.push_back(q);
      bodies.insert("object:" + name);
    }
    int hits = 0, misses = 0;
    for (int s = 0; s < samples; ++s) {
      const JointVector q = s == 0                                 ? home
                            : s <= static_cast<int>(placed.size()) ? placed[s - 1]
                                                                   : randomConfiguration(arm, rng);
      const bool hit = world.inCollision(q);
      const std::optional<Contact> contact = world.explain(q);
      if (hit != contact.has_value())
        return ::testing::AssertionFailure()
               << "at " << describe(q) << " inCollision says " << (hit ? "true" : "false")
               << " but explain "
               << (contact ? "reports " + contact->describe() : std::string("finds no contact"));
      if (s > 0 && s <= static_cast<int>(placed.size()) && !hit)
        return ::testing::AssertionFailure()
               << "an object on the tool link's body at " << describe(q) << " does not collide";
      if (!contact) {
        ++misses;
        continue;
      }
      ++hits;
      if (!bodies.contains(contact->first) || !bodies.contains(contact->second) ||
          contact->first == contact->second)
        return ::testing::AssertionFailure()
               << "explain at " << describe(q) << " reports '" << contact->describe()
               << "', not two of the arm's links and objects";
    }
    if (hits == 0 || misses == 0)
      return ::testing::AssertionFailure()
             << "expected both collisions and free configurations "
             << "among " << samples << " samples (" << hits << " collisions)";
    return ::testing::AssertionSuccess() << hits << " collisions in " << samples << " samples";
  });
}

inline ::testing::AssertionResult checkIgnoredMode(CollisionWorld& world, const ArmModel& arm,
                                                   int samples = 50, unsigned seed = 2) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    const JointVector home = homeConfiguration(arm);
    std::vector<JointVector> qs{home};
    std::vector<char> empty_answers;
    for (int s = 1; s < samples; ++s) qs.push_back(randomConfiguration(arm, rng));
    for (const JointVector& q : qs) empty_answers.push_back(world.inCollision(q));
    const std::vector<int> links = linksWithBodies(arm);
    if (links.empty()) return ::testing::AssertionFailure() << "the arm has no collision bodies";
    world.addObject(objectOnLink(arm, "ghost", links.back(), home, 0.05));
    MANIP_CONFORMANCE_REQUIRE(collidesAs(world, home, true, "an object on the arm"));
    world.setObjectMode("ghost", ObjectMode::ignored, home);
    for (size_t k = 0; k < qs.size(); ++k)
      MANIP_CONFORMANCE_REQUIRE(collidesAs(world, qs[k], empty_answers[k] != 0,
                                           "an ignored object (the answer of the empty world)"));
    world.setObjectMode("ghost", ObjectMode::obstacle, home);
    return collidesAs(world, home, true, "the ignored object made an obstacle again");
  });
}

inline ::testing::AssertionResult checkAttachedFollowsTool(CollisionWorld& world,
                                                           const ArmModel& arm, int samples = 50,
                                                           unsigned seed = 3) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    const JointVector home = homeConfiguration(arm);
    // A box 10 cm ahead of the tool, 8 mm to its left, turned by 0.25 rad.
    const PlanarPose start = inToolFrame(arm, home, 0.10, 0.008, 0.25);
    world.addObject({"carried", Shape::box({0.02, 0.03, 0.05}), start, 0.0});
    world.setObjectMode("carried", ObjectMode::attached, home);
    if (!samePose(world.objectPose("carried", home), start))
      return ::testing::AssertionFailure()
             << "attached at home, objectPose " << describe(world.objectPose("carried", home))
             << " is not where it was " << describe(start);
    for (int s = 0; s < samples; ++s) {
      const JointVector q = randomConfiguration(arm, rng);
      const PlanarPose expected = inToolFrame(arm, q, 0.10, 0.008, 0.25);
      const PlanarPose got = world.objectPose("carried", q);
      if (!samePose(got, expected))
        return ::testing::AssertionFailure()
               << "attached object at " << describe(q) << ": objectPose " << describe(got)
               << ", but it should keep its pose in the tool frame: " << describe(expected);
    }
    return ::testing::AssertionSuccess();
  });
}

inline ::testing::AssertionResult checkAttachedMayTouchHoldingLink(CollisionWorld& world,
                                                                   const ArmModel& arm) {
  return guarded([&]() -> ::testing::AssertionResult {
    const int tool_link = static_cast<int>(arm.links().size()) - 1;
    if (arm.links()[tool_link].bodies.empty())
      return ::testing::AssertionFailure() << "the tool link has no collision bodies";
    const JointVector home = homeConfiguration(arm);
    JointVector turned = home;
    turned[0] += (arm.joints()[0].upper - home[0]) / 2;
    world.addObject(objectOnLink(arm, "held", tool_link, home, 0.005));
    MANIP_CONFORMANCE_REQUIRE(collidesAs(world, home, true, "an object on the tool link"));
    world.setObjectMode("held", ObjectMode::attached, home);
    MANIP_CONFORMANCE_REQUIRE(
        collidesAs(world, home, false, "an object attached inside the tool link holding it"));
    return collidesAs(world, turned, false,
                      "an object attached inside the tool link, the arm turned at joint 0");
  });
}

inline ::testing::AssertionResult checkAttachedHitsObjects(CollisionWorld& world,
                                                           const ArmModel& arm) {
  return guarded([&]() -> ::testing::AssertionResult {
    const JointVector home = homeConfiguration(arm);
    JointVector turned = home;
    turned[0] += (arm.joints()[0].upper - home[0]) / 2;
    // A piece 10 cm ahead of the tool, and a block where it will be carried to.
    const PlanarPose piece = inToolFrame(arm, home, 0.10, 0.0, 0.0);
    const PlanarPose block = inToolFrame(arm, turned, 0.10, 0.0, 0.0);
    world.addObject(cylinderAt("carried", piece.x, piece.y, 0.01));
    world.addObject(cylinderAt("block", block.x, block.y, 0.02));
    MANIP_CONFORMANCE_REQUIRE(collidesAs(world, home, false, "set-up: two objects off the arm"));
    MANIP_CONFORMANCE_REQUIRE(collidesAs(world, turned, false, "set-up: two objects off the arm"));
    world.setObjectMode("carried", ObjectMode::attached, home);
    MANIP_CONFORMANCE_REQUIRE(collidesAs(world, home, false, "attached, at home"));
    MANIP_CONFORMANCE_REQUIRE(
        collidesAs(world, turned, true, "an attached object carried onto another object"));
    if (!names(*world.explain(turned), "object:carried"))
      return ::testing::AssertionFailure()
             << "explain does not name the carried object: " << world.explain(turned)->describe();
    return ::testing::AssertionSuccess();
  });
}

inline ::testing::AssertionResult checkRejectsInvalidObjects(CollisionWorld& world,
                                                             const ArmModel& arm) {
  return guarded([&]() -> ::testing::AssertionResult {
    const JointVector home = homeConfiguration(arm);
    const std::vector<int> links = linksWithBodies(arm);
    if (links.empty()) return ::testing::AssertionFailure() << "the arm has no collision bodies";
    const PlanarPose away = farAway(arm);
    world.addObject(cylinderAt("first", away.x, away.y, 0.02));
    // The invalid objects lie on the arm: one half-added would show as a collision.
    const ObjectSpec on = objectOnLink(arm, "x", links.back(), home);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto with = [&](std::string name, Shape shape, PlanarPose pose) {
      return ObjectSpec{std::move(name), std::move(shape), pose, 0.0};
    };
    const std::vector<std::pair<std::string, ObjectSpec>> invalid = {
        {"a duplicate name", with("first", on.shape, on.pose)},
        {"an empty name", with("", on.shape, on.pose)},
        {"a box of zero width", with("flat", Shape::box({0.02, 0.0, 0.05}), on.pose)},
        {"a box of negative length", with("negative", Shape::box({-0.02, 0.02, 0.05}), on.pose)},
        {"a cylinder of zero radius", with("thin", Shape::cylinder(0.0, 0.05), on.pose)},
        {"a cylinder of negative height", with("low", Shape::cylinder(0.01, -0.05), on.pose)},
        {"a NaN x", with("nan_x", on.shape, {nan, on.pose.y, 0.0})},
        {"a NaN y", with("nan_y", on.shape, {on.pose.x, nan, 0.0})},
        {"a NaN heading", with("nan_heading", on.shape, {on.pose.x, on.pose.y, nan})},
    };
    for (const auto& entry : invalid)  // not a structured binding: clang 14 cannot capture one
      MANIP_CONFORMANCE_REQUIRE(throwsError("addObject of an object with " + entry.first,
                                            [&] { world.addObject(entry.second); }));
    MANIP_CONFORMANCE_REQUIRE(collidesAs(world, home, false, "after rejecting invalid objects"));
    if (!samePose(world.objectPose("first", home), away))
      return ::testing::AssertionFailure() << "rejecting a duplicate name moved the original";
    world.addObject(with("nan_x", on.shape, on.pose));  // a rejected name was not taken
    return collidesAs(world, home, true, "a valid object under a once rejected name");
  });
}

inline ::testing::AssertionResult checkRejectsUnknownNames(CollisionWorld& world,
                                                           const ArmModel& arm) {
  return guarded([&]() -> ::testing::AssertionResult {
    const JointVector home = homeConfiguration(arm);
    const PlanarPose away = farAway(arm);
    world.addObject(cylinderAt("known", away.x, away.y, 0.02));
    MANIP_CONFORMANCE_REQUIRE(
        throwsError("moveObject('unknown')", [&] { world.moveObject("unknown", away); }));
    MANIP_CONFORMANCE_REQUIRE(
        throwsError("removeObject('unknown')", [&] { world.removeObject("unknown"); }));
    MANIP_CONFORMANCE_REQUIRE(throwsError("setObjectMode('unknown')", [&] {
      world.setObjectMode("unknown", ObjectMode::ignored, home);
    }));
    MANIP_CONFORMANCE_REQUIRE(
        throwsError("objectPose('unknown')", [&] { world.objectPose("unknown", home); }));
    if (!samePose(world.objectPose("known", home), away))
      return ::testing::AssertionFailure() << "the known object moved";
    return ::testing::AssertionSuccess();
  });
}

inline ::testing::AssertionResult checkCloneIndependent(CollisionWorld& world,
                                                        const ArmModel& arm) {
  return guarded([&]() -> ::testing::AssertionResult {
    const JointVector home = homeConfiguration(arm);
    const std::vector<int> links = linksWithBodies(arm);
    if (links.empty()) return ::testing::AssertionFailure() << "the arm has no collision bodies";
    const PlanarPose away = farAway(arm);
    world.addObject(objectOnLink(arm, "shared", links.back(), home));
    std::unique_ptr<CollisionWorld> copy = world.clone();
    if (!copy) return ::testing::AssertionFailure() << "clone() returned null";
    MANIP_CONFORMANCE_REQUIRE(collidesAs(*copy, home, true, "the clone of a world with an object"));
    copy->removeObject("shared");
    MANIP_CONFORMANCE_REQUIRE(collidesAs(*copy, home, false, "the clone, its object removed"));
    MANIP_CONFORMANCE_REQUIRE(
        collidesAs(world, home, true, "the original, after its clone removed the object"));
    copy->addObject(objectOnLink(arm, "only_in_copy", links.front(), home));
    MANIP_CONFORMANCE_REQUIRE(
        throwsError("the original's objectPose of an object added to the clone",
                    [&] { world.objectPose("only_in_copy", home); }));
    world.moveObject("shared", away);
    MANIP_CONFORMANCE_REQUIRE(collidesAs(world, home, false, "the original, object moved away"));
    MANIP_CONFORMANCE_REQUIRE(
        collidesAs(*copy, home, true, "the clone, after the original moved its object"));
    std::unique_ptr<CollisionWorld> second = copy->clone();
    copy->setObjectMode("only_in_copy", ObjectMode::ignored, home);
    copy.reset();
    return collidesAs(*second, home, true, "a clone of the clone, the clone changed and gone");
  });
}

// checkSegment answers what inCollision says of each of its configurations, one by one: it
// collides exactly when one of them does, and checks all of them when none does. Segments
// from random configurations, of 1 to 200 steps, among objects placed on the arm.
inline ::testing::AssertionResult checkSegmentAgrees(CollisionWorld& world, const ArmModel& arm,
                                                     int segments = 200, unsigned seed = 3) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    const std::vector<int> links = linksWithBodies(arm);
    if (links.empty()) return ::testing::AssertionFailure() << "the arm has no collision bodies";
    for (int k = 0; k < 3; ++k)
      world.addObject(objectOnLink(arm, "segment_piece" + std::to_string(k), links.back(),
                                   randomConfiguration(arm, rng), 0.02));
    int colliding = 0;
    for (int s = 0; s < segments; ++s) {
      const JointVector from = randomConfiguration(arm, rng), to = randomConfiguration(arm, rng);
      const int steps = 1 + s % 200;
      bool any = false;
      for (int k = 1; k <= steps && !any; ++k)
        any = world.inCollision(from + (to - from) * (static_cast<double>(k) / steps));
      const CollisionWorld::SegmentCheck check = world.checkSegment(from, to, steps);
      if (check.collides != any || check.checked < 1 || check.checked > steps ||
          (!any && check.checked != steps))
        return ::testing::AssertionFailure()
               << "checkSegment from " << describe(from) << " to " << describe(to) << " in "
               << steps << " steps says " << (check.collides ? "collides" : "free") << " after "
               << check.checked << " checks; inCollision, step by step, says "
               << (any ? "collides" : "free");
      colliding += any;
    }
    if (colliding == 0 || colliding == segments)
      return ::testing::AssertionFailure() << "expected both colliding and free segments ("
                                           << colliding << " of " << segments << " collide)";
    return ::testing::AssertionSuccess() << colliding << " of " << segments << " segments collide";
  });
}

}  // namespace manip::testing
