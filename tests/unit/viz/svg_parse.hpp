#pragma once
// A minimal reader of the SVG text SvgDocument writes (one element per line, attributes in
// double quotes), enough for tests to count elements and read their attributes.
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace fleetmap::viz::testing {

struct Element {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::string text;  // character data of <text> elements, still escaped
  double Num(const std::string& key) const { return std::stod(attrs.at(key)); }
};

inline std::vector<Element> ParseElements(const std::string& svg) {
  static const std::regex kElement(R"(<([a-z]+)((?:\s+[A-Za-z][A-Za-z0-9:-]*="[^"]*")*)\s*(/>|>([^<]*)</\1>|>))");
  static const std::regex kAttr(R"re(([A-Za-z][A-Za-z0-9:-]*)="([^"]*)")re");
  std::vector<Element> out;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), kElement);
       it != std::sregex_iterator(); ++it) {
    Element e;
    e.name = (*it)[1];
    const std::string attrs = (*it)[2];
    for (auto a = std::sregex_iterator(attrs.begin(), attrs.end(), kAttr);
         a != std::sregex_iterator(); ++a)
      e.attrs[(*a)[1]] = (*a)[2];
    e.text = (*it)[4];
    out.push_back(std::move(e));
  }
  return out;
}

// Elements named `name` whose attribute `key` equals `value` (any value when `key` is empty).
inline std::vector<Element> Select(const std::vector<Element>& elements, const std::string& name,
                                   const std::string& key = "", const std::string& value = "") {
  std::vector<Element> out;
  for (const Element& e : elements) {
    if (e.name != name) continue;
    if (!key.empty() && (!e.attrs.count(key) || e.attrs.at(key) != value)) continue;
    out.push_back(e);
  }
  return out;
}

}  // namespace fleetmap::viz::testing
