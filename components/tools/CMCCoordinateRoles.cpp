#include "tools/CMCCoordinateRoles.h"

#include "framework/Diagnostics.h"
#include "framework/Registry.h"

#include <fnmatch.h>

#include <algorithm>

namespace kneesim {

namespace {

std::string where(const CMCCoordinateList& list) { return list.location.str() + ": <" + list.property + ">"; }

std::string joined(const Model& model, const std::vector<std::size_t>& indices) {
  const auto coords = model.coordinates();
  std::string out;
  for (std::size_t i : indices) out += (out.empty() ? "" : ", ") + coords[i]->name();
  return out;
}

bool contains(const std::vector<std::size_t>& v, std::size_t i) { return std::find(v.begin(), v.end(), i) != v.end(); }

}  // namespace

std::vector<std::size_t> matchCoordinates(const Model& model, const CMCCoordinateList& list) {
  const auto coords = model.coordinates();
  std::vector<std::string> names;
  for (const Coordinate* c : coords) names.push_back(c->name());
  std::vector<bool> matched(coords.size(), false);
  for (const std::string& pattern : list.patterns) {
    bool any = false;
    for (std::size_t i = 0; i < coords.size(); ++i)
      if (fnmatch(pattern.c_str(), names[i].c_str(), 0) == 0) matched[i] = any = true;
    if (!any) {
      const std::string nearest = nearestName(pattern, names);
      throw InputError(where(list) + " names '" + pattern + "', which matches no coordinate of the model " + model.name() +
                       (nearest.empty() ? std::string() : " (did you mean '" + nearest + "'?)") +
                       "; list coordinate names of the model, or globs (* ? [..]) that match some");
    }
  }
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < coords.size(); ++i)
    if (matched[i]) out.push_back(i);
  return out;
}

CMCCoordinateRoles resolveCoordinateRoles(const Model& model, const std::vector<std::size_t>& tracked, const CMCCoordinateList& prescribed,
                                          const CMCCoordinateList& free, const CMCCoordinateList& zeroAcceleration) {
  const auto coords = model.coordinates();
  CMCCoordinateRoles roles;
  roles.prescribed = matchCoordinates(model, prescribed);
  roles.free = matchCoordinates(model, free);
  roles.zeroAcceleration = matchCoordinates(model, zeroAcceleration);

  // One role per coordinate.
  auto overlap = [&](const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) {
    std::vector<std::size_t> both;
    for (std::size_t i : a)
      if (contains(b, i)) both.push_back(i);
    return both;
  };
  if (const auto both = overlap(tracked, roles.prescribed); !both.empty())
    throw InputError(where(prescribed) + ": " + joined(model, both) + " is tracked (an active task of task_set_file) and prescribed; a coordinate "
                     "has one role: drop it from <prescribed_coordinates> or turn its task off (<on>false</on>)");
  if (const auto both = overlap(tracked, roles.free); !both.empty())
    throw InputError(where(free) + ": " + joined(model, both) + " is tracked (an active task of task_set_file) and listed as free; a free "
                     "coordinate is driven by the loads alone: drop it from <free_coordinates> or turn its task off (<on>false</on>)");
  if (const auto both = overlap(roles.prescribed, roles.free); !both.empty())
    throw InputError(where(free) + ": " + joined(model, both) + " is prescribed (" + prescribed.location.str() + ") and free; a coordinate "
                     "has one role: drop it from one of the two lists");

  // q_x: free, unlocked coordinates.
  if (roles.sixDof()) {
    std::vector<std::size_t> locked;
    for (std::size_t i : roles.zeroAcceleration)
      if (coords[i]->locked()) locked.push_back(i);
    if (locked.size() == roles.zeroAcceleration.size())
      throw InputError(where(zeroAcceleration) + " asks for the 6-dof mode, but its coordinates (" + joined(model, locked) + ") are all locked in " +
                       coords[locked.front()]->location().str() + " (and beside it): the knee has no secondary motion to hold. Unlock them "
                       "(<locked>false</locked>) in the model CMC runs (inverse kinematics may keep them locked), or leave "
                       "<zero_acceleration_coordinates> empty for CMC of a constrained knee");
    std::vector<std::size_t> outside;
    for (std::size_t i : roles.zeroAcceleration)
      if (!contains(roles.free, i)) outside.push_back(i);
    if (!outside.empty())
      throw InputError(where(zeroAcceleration) + ": " + joined(model, outside) + " is not among the free coordinates (" + free.location.str() +
                       "); q_x are secondary coordinates driven by the loads: add it to <free_coordinates>" +
                       (contains(tracked, outside.front()) ? " and turn its task off" : "") +
                       (contains(roles.prescribed, outside.front()) ? " and drop it from <prescribed_coordinates>" : ""));
  }
  std::vector<std::size_t> locked;
  for (std::size_t i : roles.prescribed)
    if (coords[i]->locked()) locked.push_back(i);
  if (!locked.empty())
    throw InputError(where(prescribed) + ": " + joined(model, locked) + " is locked in the model (" + coords[locked.front()]->location().str() +
                     "), so it cannot follow the desired kinematics: unlock it (<locked>false</locked>) in the model CMC runs, or drop it "
                     "from <prescribed_coordinates>");
  for (std::size_t i : roles.free)
    if (coords[i]->locked()) locked.push_back(i);
  if (!locked.empty())
    throw InputError(where(free) + ": " + joined(model, locked) + " is locked in the model (" + coords[locked.front()]->location().str() +
                     "), so it cannot move with the loads: unlock it (<locked>false</locked>) in the model CMC runs, or drop it from "
                     "<free_coordinates>");
  return roles;
}

}  // namespace kneesim
