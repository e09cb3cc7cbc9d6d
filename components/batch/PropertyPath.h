#pragma once
// The properties a variation names: "model:PATH/PROPERTY" or "setup:PATH/PROPERTY" below a tree's root, where a
// path segment "*" matches every child at that level, and "PROPERTY[i]" names element i (from 0) of a property of
// several numbers (a frame's orientation or translation, a list), so that one number of it is varied and the others
// keep their values (private to the batch area).
#include "framework/Component.h"

#include <string>
#include <vector>

namespace kneesim::batch::detail {

struct PropertyRef {
  Component* component = nullptr;
  ValuePropertyBase* property = nullptr;
  int element = -1;  // -1: the whole property; else the index of the number varied
};

// Every property that `spec` (with its model:/setup: prefix) names below `root`. Throws InputError, `where` first,
// with the nearest names when a segment or the property matches nothing, or when the property holds components;
// for an element, when the property is not one of numbers or has no such element (with its element count).
std::vector<PropertyRef> findProperties(Component& root, const std::string& spec, const std::string& where);

// The text of `property` with element `element` set to `value` (the others as they are); "" in `problem` or why not.
std::string withElement(const ValuePropertyBase& property, int element, double value, std::string& problem);
// Element `element` of the property's numbers (NaN when it has none there).
double elementValue(const ValuePropertyBase& property, int element);

}  // namespace kneesim::batch::detail
