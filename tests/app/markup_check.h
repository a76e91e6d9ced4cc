// A small well-formedness checker for the report's SVG and HTML, shared by
// the report and chart suites.
#pragma once

#include <doctest/doctest.h>

#include <cctype>
#include <set>
#include <string>
#include <vector>

namespace markup_check {

// Every opened tag closed in order, attribute values quoted, entities well
// formed, one root. In HTML mode the doctype and void elements are allowed
// and <style> content is raw text.

struct XmlResult {
  bool ok = false;
  std::string error;
  std::string root;
  std::string root_xmlns;
  std::size_t elements = 0;
};

inline bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_' || c == ':' || c == '.';
}

inline bool entity_ok(const std::string& s, std::size_t amp) {
  const std::size_t semi = s.find(';', amp);
  if (semi == std::string::npos || semi == amp + 1 || semi - amp > 10) return false;
  const std::string body = s.substr(amp + 1, semi - amp - 1);
  if (body[0] == '#') {
    if (body.size() < 2) return false;
    const bool hex = body[1] == 'x';
    for (std::size_t i = hex ? 2 : 1; i < body.size(); ++i) {
      if (hex ? std::isxdigit(static_cast<unsigned char>(body[i])) == 0
              : std::isdigit(static_cast<unsigned char>(body[i])) == 0) {
        return false;
      }
    }
    return true;
  }
  for (const char c : body) {
    if (std::isalpha(static_cast<unsigned char>(c)) == 0) return false;
  }
  return true;
}

inline XmlResult check_markup(const std::string& s, bool html) {
  static const std::set<std::string> kVoid = {"meta", "link", "br", "img", "hr", "input"};
  XmlResult r;
  std::vector<std::string> stack;
  bool root_closed = false;
  auto fail = [&](const std::string& why, std::size_t at) {
    r.error = why + " at offset " + std::to_string(at);
    return r;
  };
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c != '<') {
      if (c == '&' && !entity_ok(s, i)) return fail("bad entity", i);
      if (stack.empty() && std::isspace(static_cast<unsigned char>(c)) == 0) return fail("text outside the root", i);
      ++i;
      continue;
    }
    if (s.compare(i, 4, "<!--") == 0) {
      const std::size_t end = s.find("-->", i);
      if (end == std::string::npos) return fail("unterminated comment", i);
      i = end + 3;
      continue;
    }
    if (s.compare(i, 2, "<!") == 0) {
      if (!html || !stack.empty()) return fail("unexpected <!", i);
      i = s.find('>', i) + 1;
      continue;
    }
    if (s.compare(i, 2, "</") == 0) {
      const std::size_t end = s.find('>', i);
      if (end == std::string::npos) return fail("unterminated end tag", i);
      const std::string name = s.substr(i + 2, end - i - 2);
      if (stack.empty() || stack.back() != name) {
        return fail("</" + name + "> does not close <" + (stack.empty() ? "" : stack.back()) + ">", i);
      }
      stack.pop_back();
      if (stack.empty()) root_closed = true;
      i = end + 1;
      continue;
    }
    std::size_t p = i + 1;
    while (p < s.size() && is_name_char(s[p])) ++p;
    const std::string name = s.substr(i + 1, p - i - 1);
    if (name.empty()) return fail("empty tag name", i);
    if (stack.empty() && root_closed) return fail("second root element", i);
    const bool is_root = stack.empty() && r.root.empty();
    if (is_root) r.root = name;
    ++r.elements;
    std::set<std::string> seen;
    bool self_closing = false;
    while (true) {
      while (p < s.size() && std::isspace(static_cast<unsigned char>(s[p])) != 0) ++p;
      if (p >= s.size()) return fail("unterminated tag <" + name, i);
      if (s.compare(p, 2, "/>") == 0) {
        self_closing = true;
        p += 2;
        break;
      }
      if (s[p] == '>') {
        ++p;
        break;
      }
      const std::size_t a0 = p;
      while (p < s.size() && is_name_char(s[p])) ++p;
      const std::string attr = s.substr(a0, p - a0);
      if (attr.empty()) return fail("bad attribute in <" + name, p);
      if (!seen.insert(attr).second) return fail("duplicate attribute " + attr, p);
      if (p >= s.size() || s[p] != '=') return fail("attribute " + attr + " without value", p);
      ++p;
      if (p >= s.size() || (s[p] != '"' && s[p] != '\'')) return fail("unquoted attribute " + attr, p);
      const char quote = s[p];
      const std::size_t close = s.find(quote, p + 1);
      if (close == std::string::npos) return fail("unbalanced quote in " + attr, p);
      const std::string value = s.substr(p + 1, close - p - 1);
      if (value.find('<') != std::string::npos) return fail("'<' in attribute " + attr, p);
      for (std::size_t k = 0; k < value.size(); ++k) {
        if (value[k] == '&' && !entity_ok(value, k)) return fail("bad entity in attribute " + attr, p);
      }
      if (is_root && attr == "xmlns") r.root_xmlns = value;
      p = close + 1;
    }
    i = p;
    if (self_closing || (html && kVoid.count(name) > 0)) {
      if (stack.empty()) root_closed = true;
      continue;
    }
    if (html && (name == "style" || name == "script")) {
      const std::size_t end = s.find("</" + name + ">", i);
      if (end == std::string::npos) return fail("unterminated <" + name + ">", i);
      i = end + name.size() + 3;
      continue;
    }
    stack.push_back(name);
  }
  if (!stack.empty()) return fail("<" + stack.back() + "> never closed", s.size());
  if (r.root.empty()) return fail("no root element", 0);
  r.ok = true;
  return r;
}

inline void check_svg(const std::string& svg, const std::string& what) {
  INFO(what);
  const XmlResult x = check_markup(svg, false);
  INFO(x.error);
  CHECK(x.ok);
  CHECK(x.root == "svg");
  CHECK(x.root_xmlns == "http://www.w3.org/2000/svg");
  CHECK(x.elements > 10);
}

}  // namespace markup_check
