// A small XML tokenizer for our model files (the URDF subset of io/urdf.hpp): elements, attributes in
// single or double quotes, text, comments, the <?xml?> declaration and the five predefined entities.
// It refuses what it does not support (DOCTYPE, CDATA, other processing instructions, numeric entities)
// and reports every error as "file:line: ...", quoting at most 60 characters of any name. Iterative, with a
// depth limit, and linear in the input (duplicate attributes found by a hash set), so any input is safe.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

#include "minnorm/io/parse_error.hpp"

namespace minnorm::io {

struct XmlAttribute {
  std::string name, value;
};

struct XmlElement {
  std::string name;
  int line = 0;
  std::vector<XmlAttribute> attributes;
  std::vector<std::unique_ptr<XmlElement>> children;
  std::string text;  // concatenated character data directly inside this element, entities decoded

  const std::string* attribute(std::string_view n) const {
    for (const XmlAttribute& a : attributes)
      if (a.name == n) return &a.value;
    return nullptr;
  }
};

struct XmlDocument {
  std::string source;  // file name for messages
  std::unique_ptr<XmlElement> root;
};

namespace detail {
inline bool xml_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
         c == '.' || c == ':';
}
inline bool xml_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

class XmlCursor {
 public:
  XmlCursor(std::string_view text, std::string_view source) : s_(text), source_(source) {}
  bool done() const { return i_ >= s_.size(); }
  char peek(std::size_t k = 0) const { return i_ + k < s_.size() ? s_[i_ + k] : '\0'; }
  bool starts_with(std::string_view p) const { return s_.substr(i_, p.size()) == p; }
  void advance(std::size_t n = 1) {
    for (std::size_t k = 0; k < n && i_ < s_.size(); ++k, ++i_)
      if (s_[i_] == '\n') ++line_;
  }
  void skip_space() {
    while (!done() && xml_space(peek())) advance();
  }
  int line() const { return line_; }
  [[noreturn]] void fail(const std::string& what) const { parse_fail(source_, line_, what); }
  [[noreturn]] void fail_at(int line, const std::string& what) const { parse_fail(source_, line, what); }
  std::string name() {
    const std::size_t b = i_;
    while (!done() && xml_name_char(peek())) advance();
    if (b == i_)
      fail(done() ? "unexpected end of file, expected a name"
                  : "expected a name, found '" + printable(std::string(1, peek())) + "'");
    return std::string(s_.substr(b, i_ - b));
  }
  // Character data up to (not including) `stop`, with entities decoded.
  std::string chars_until(char stop, const char* what) {
    std::string out;
    while (true) {
      if (done()) fail(std::string("unexpected end of file in ") + what);
      const char c = peek();
      if (c == stop) return out;
      if (c == '<') fail(std::string("'<' in ") + what);
      if (c == '&') {
        out += entity();
        continue;
      }
      out += c;
      advance();
    }
  }
  void expect(std::string_view p, const std::string& what) {
    if (!starts_with(p)) fail("expected '" + std::string(p) + "' " + what);
    advance(p.size());
  }
  // Skips past `end`; fails with `what` if it never comes.
  void skip_past(std::string_view end, const std::string& what, int start_line) {
    const std::size_t k = s_.find(end, i_);
    if (k == std::string_view::npos) fail_at(start_line, what);
    advance(k + end.size() - i_);
  }

 private:
  char entity() {
    static constexpr std::pair<std::string_view, char> known[] = {
        {"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'}, {"&apos;", '\''}};
    for (const auto& [k, c] : known)
      if (starts_with(k)) {
        advance(k.size());
        return c;
      }
    fail("unsupported entity reference (only &lt; &gt; &amp; &quot; &apos;)");
  }
  std::string_view s_;
  std::string_view source_;
  std::size_t i_ = 0;
  int line_ = 1;
};
}  // namespace detail

inline constexpr int kXmlMaxDepth = 64;

inline XmlDocument parse_xml(std::string_view text, std::string_view source = "<xml>") {
  detail::XmlCursor c(text, source);
  XmlDocument doc{std::string(source), nullptr};
  std::vector<XmlElement*> stack;
  if (c.starts_with("\xEF\xBB\xBF")) c.advance(3);  // UTF-8 byte order mark
  while (true) {
    if (stack.empty()) c.skip_space();
    if (c.done()) break;
    const int line = c.line();
    if (c.peek() != '<') {
      if (stack.empty()) c.fail("text outside the root element");
      std::string t;
      while (!c.done() && c.peek() != '<') {
        if (c.peek() == '&') {
          t += c.chars_until('<', "text");
          break;
        }
        t += c.peek();
        c.advance();
      }
      stack.back()->text += t;
      continue;
    }
    if (c.starts_with("<!--")) {
      c.advance(4);
      c.skip_past("-->", "unterminated comment", line);
      continue;
    }
    if (c.starts_with("<?")) {
      if (!c.starts_with("<?xml") || doc.root || !stack.empty() || line != 1)
        c.fail("unsupported processing instruction (only <?xml ...?> on the first line)");
      c.advance(2);
      c.skip_past("?>", "unterminated <?xml declaration", line);
      continue;
    }
    if (c.starts_with("<!")) c.fail("unsupported markup (DOCTYPE, CDATA): only elements, text and comments");
    if (c.starts_with("</")) {
      c.advance(2);
      const std::string n = c.name();
      c.skip_space();
      if (c.peek() != '>') c.fail("unterminated closing tag </" + shorten(n));
      c.advance();
      if (stack.empty()) c.fail("closing tag </" + shorten(n) + "> without an opening tag");
      if (stack.back()->name != n)
        c.fail("closing tag </" + shorten(n) + "> does not match <" + shorten(stack.back()->name) +
               "> opened on line " + std::to_string(stack.back()->line));
      stack.pop_back();
      continue;
    }
    // Opening tag.
    c.advance();
    auto el = std::make_unique<XmlElement>();
    el->line = line;
    el->name = c.name();
    bool self_closing = false;
    // Names seen in this tag: a linear scan of the earlier attributes made a 100,000-attribute tag take 13 s.
    std::unordered_set<std::string> names;
    while (true) {
      const bool had_space = !c.done() && detail::xml_space(c.peek());
      c.skip_space();
      if (c.done()) c.fail_at(line, "unterminated tag <" + shorten(el->name));
      if (c.peek() == '>') {
        c.advance();
        break;
      }
      if (c.starts_with("/>")) {
        c.advance(2);
        self_closing = true;
        break;
      }
      if (!had_space) c.fail("tag <" + shorten(el->name) + ">: expected a space before the next attribute");
      XmlAttribute a;
      a.name = c.name();
      c.skip_space();
      c.expect("=", "after attribute '" + shorten(a.name) + "' of <" + shorten(el->name) + ">");
      c.skip_space();
      const char q = c.peek();
      if (q != '"' && q != '\'')
        c.fail("attribute '" + shorten(a.name) + "' of <" + shorten(el->name) + ">: value must be quoted");
      c.advance();
      a.value = c.chars_until(q, ("attribute '" + shorten(a.name) + "' of <" + shorten(el->name) + ">").c_str());
      c.advance();
      if (!names.insert(a.name).second)
        c.fail("<" + shorten(el->name) + ">: duplicate attribute '" + shorten(a.name) + "'");
      el->attributes.push_back(std::move(a));
    }
    XmlElement* raw = el.get();
    if (stack.empty()) {
      if (doc.root) c.fail_at(line, "a second root element <" + shorten(el->name) + ">");
      doc.root = std::move(el);
    } else {
      stack.back()->children.push_back(std::move(el));
    }
    if (!self_closing) {
      if (static_cast<int>(stack.size()) >= kXmlMaxDepth)
        c.fail_at(line, "elements nested deeper than " + std::to_string(kXmlMaxDepth));
      stack.push_back(raw);
    }
  }
  if (!stack.empty())
    c.fail("unexpected end of file: <" + shorten(stack.back()->name) + "> opened on line " +
           std::to_string(stack.back()->line) + " is not closed");
  if (!doc.root) c.fail("no root element");
  return doc;
}

}  // namespace minnorm::io
