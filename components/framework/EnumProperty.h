#pragma once
// Choices as typed properties. The allowed names are declared once, with the enum they map to:
//
//   const Choices<Law>& lawChoices() {
//     static const Choices<Law> c{{{Law::Linear, "linear"}, {Law::Logarithmic, "nonlinear", {"logarithmic"}}}};
//     return c;
//   }
//   EnumProperty<Law> law{this, "law", Law::Linear, lawChoices(), "Pressure law"};
//
// The XML reader parses the text once, at read time: any case, surrounding white space ignored, the
// first name of an option or one of its aliases. Anything else is an error at file:line that lists the
// allowed names. text() gives the first (canonical) name; list-types shows the names. A component then
// holds the enum and never compares a choice as text while it runs.
#include "framework/Property.h"

#include <functional>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace kneesim {

template <class E>
class Choices {
 public:
  struct Option {
    E value;
    std::string name;                  // canonical: what text() writes
    std::vector<std::string> aliases;  // also accepted (OpenSim's or older KneeSim names)
  };
  // Called for a name that is none of the options; returns why it is refused (e.g. "an OpenSim integrator
  // that KneeSim does not provide"), or "" for a plain unknown name.
  using Explain = std::function<std::string(const std::string& text)>;

  Choices(std::initializer_list<Option> options, Explain explain = {}) : options_(options), explain_(std::move(explain)) {
    if (options_.empty()) throw std::logic_error("Choices: no options");
  }

  // "" on success (out set), else what is wrong with the text.
  std::string parse(const std::string& text, E& out) const {
    const std::string t = property_text::trim(text);
    for (const Option& o : options_) {
      bool match = property_text::equalsIgnoringCase(t, o.name);
      for (const std::string& a : o.aliases) match = match || property_text::equalsIgnoringCase(t, a);
      if (match) {
        out = o.value;
        return "";
      }
    }
    const std::string why = explain_ ? explain_(t) : std::string();
    return "'" + t + "' " + (why.empty() ? "is not known" : why);  // the reader adds "it must be one of ..."
  }
  // Throws std::invalid_argument with parse()'s message (for command-line values).
  E parseOrThrow(const std::string& text, const std::string& what) const {
    E value = options_.front().value;
    if (const std::string problem = parse(text, value); !problem.empty()) throw std::invalid_argument(what + " " + problem + "; use one of " + allowed());
    return value;
  }
  const std::string& name(E value) const {
    for (const Option& o : options_)
      if (o.value == value) return o.name;
    throw std::logic_error("Choices: a value without a name");
  }
  // "RungeKuttaMerson, CPodes, CVODE" (canonical names; aliases in parentheses).
  std::string allowed() const {
    std::string s;
    for (const Option& o : options_) {
      s += (s.empty() ? "" : ", ") + o.name;
      if (!o.aliases.empty()) s += " (or " + property_text::format(o.aliases) + ")";
    }
    return s;
  }
  const std::vector<Option>& options() const { return options_; }

 private:
  std::vector<Option> options_;
  Explain explain_;
};

template <class E>
class EnumProperty : public ValuePropertyBase {
 public:
  // `choices` must outlive the property (a function-local static, as above).
  EnumProperty(Component* owner, const char* name, E defaultValue, const Choices<E>& choices, const char* doc)
      : ValuePropertyBase(owner, name, "", doc, false), value_(defaultValue), choices_(choices) {}

  E get() const { return value_; }
  E operator()() const { return value_; }
  void set(E v) { value_ = v; markSet(location()); }
  const Choices<E>& choices() const { return choices_; }

  std::string parseText(const std::string& text) override { return choices_.parse(text, value_); }
  std::string text() const override { return choices_.name(value_); }
  std::string typeDescription() const override { return "one of " + choices_.allowed(); }

 private:
  E value_;
  const Choices<E>& choices_;
};

}  // namespace kneesim
