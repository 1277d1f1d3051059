#include "escape.h"

#include <map>
#include <string>

namespace locogen::gen::latex {

// Free text from the spec (names, units, descriptions) for LaTeX text mode. ASCII specials are
// escaped. The spec is UTF-8, and pdflatex (texlive-latex-base, OT1 fonts, no extra packages)
// typesets most of U+00A0..U+017F as written: those characters pass through. Greek letters become
// math symbols (\ensuremath{\alpha}), the few Latin letters OT1 lacks are transliterated (Þ -> Th),
// and every other character is shown as its code point, [U+XXXX], so that any text compiles.
std::string Escape(const std::string& s) {
  // The tables keep several entries a line.
  // clang-format off
  // Code points in U+00A0..U+017F that OT1 cannot typeset, with their replacements.
  static const std::map<char32_t, const char*> kLatin = {
      {0x00AB, "\\ensuremath{\\ll}"}, {0x00BB, "\\ensuremath{\\gg}"}, {0x00D0, "D"}, {0x00DE, "Th"},
      {0x00F0, "d"}, {0x00FE, "th"}, {0x0104, "A"}, {0x0105, "a"}, {0x0110, "D"}, {0x0111, "d"},
      {0x0118, "E"}, {0x0119, "e"}, {0x0126, "H"}, {0x0127, "h"}, {0x012E, "I"}, {0x012F, "i"},
      {0x0138, "k"}, {0x013F, "L"}, {0x0140, "l"}, {0x0149, "'n"}, {0x014A, "N"}, {0x014B, "n"},
      {0x0166, "T"}, {0x0167, "t"}, {0x0172, "U"}, {0x0173, "u"}, {0x017F, "s"}};
  // Punctuation beyond U+017F that pdflatex typesets as written.
  static const std::u32string kPunctuation = U"\u2013\u2014\u2018\u2019\u201C\u201D\u2020\u2021\u2022\u2026\u2030\u20AC";
  // Greek U+0391..U+03C9 (an empty entry: not a letter); Latin look-alikes print as Latin letters.
  static const char* const kGreek[] = {
      "A", "B", "\\Gamma", "\\Delta", "E", "Z", "H", "\\Theta", "I", "K", "\\Lambda", "M", "N", "\\Xi", "O",
      "\\Pi", "P", "", "\\Sigma", "T", "\\Upsilon", "\\Phi", "X", "\\Psi", "\\Omega", "", "", "", "", "", "", "",
      "\\alpha", "\\beta", "\\gamma", "\\delta", "\\varepsilon", "\\zeta", "\\eta", "\\theta", "\\iota",
      "\\kappa", "\\lambda", "\\mu", "\\nu", "\\xi", "o", "\\pi", "\\rho", "\\varsigma", "\\sigma", "\\tau",
      "\\upsilon", "\\varphi", "\\chi", "\\psi", "\\omega"};
  // clang-format on
  static const std::map<char32_t, const char*> kGreekSymbols = {
      {0x03D1, "\\vartheta"}, {0x03D5, "\\phi"}, {0x03D6, "\\varpi"}, {0x03F1, "\\varrho"}, {0x03F5, "\\epsilon"}};
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto ch = static_cast<unsigned char>(s[i]);
    if (ch < 0x80) {
      switch (ch) {
        case '_':
        case '&':
        case '%':
        case '#':
        case '$':
        case '{':
        case '}':
          out += '\\';
          out += static_cast<char>(ch);
          break;
        case '\\': out += "\\textbackslash{}"; break;
        case '^': out += "\\textasciicircum{}"; break;
        case '~': out += "\\textasciitilde{}"; break;
        case '<': out += "\\textless{}"; break;
        case '>': out += "\\textgreater{}"; break;
        case '|': out += "\\textbar{}"; break;
        default: out += static_cast<char>(ch);
      }
      ++i;
      continue;
    }
    // One UTF-8 sequence (the spec reader has checked the encoding; a stray byte counts alone).
    const std::size_t len = ch >= 0xF0 ? 4 : ch >= 0xE0 ? 3 : ch >= 0xC0 ? 2 : 1;
    char32_t cp = len == 1 ? ch : static_cast<char32_t>(ch & (0x3F >> (len - 1)));
    std::size_t n = 1;
    while (n < len && i + n < s.size() && (static_cast<unsigned char>(s[i + n]) & 0xC0) == 0x80) {
      cp = (cp << 6) | (static_cast<unsigned char>(s[i + n]) & 0x3F);
      ++n;
    }
    const std::string bytes = s.substr(i, n);
    i += n;
    if (n != len || len == 1) cp = 0xFFFD;
    if (const auto it = kLatin.find(cp); it != kLatin.end()) {
      out += it->second;
    } else if ((cp >= 0xA0 && cp <= 0x17F) || kPunctuation.find(cp) != std::u32string::npos) {
      out += bytes;
    } else if (cp >= 0x391 && cp <= 0x3C9 && *kGreek[cp - 0x391] != '\0') {
      const char* g = kGreek[cp - 0x391];
      out += g[0] == '\\' ? std::string("\\ensuremath{") + g + "}" : std::string(g);
    } else if (const auto sym = kGreekSymbols.find(cp); sym != kGreekSymbols.end()) {
      out += std::string("\\ensuremath{") + sym->second + "}";
    } else {
      std::string hex;
      for (char32_t v = cp; v != 0 || hex.size() < 4; v >>= 4) hex.insert(hex.begin(), "0123456789ABCDEF"[v & 0xF]);
      out += "[U+" + hex + "]";
    }
  }
  return out;
}

}  // namespace locogen::gen::latex
