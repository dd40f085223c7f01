// LexLS text format: reader (strict, with file:line errors) and bit-exact writer.
#include <stride/hqp/lexls_io.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <optional>
#include <ostream>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace stride::hqp {
namespace {

constexpr int kHierEqualities = 100;
constexpr int kHierInequalities = 200;
constexpr int kHierInequalitiesWithActiveSet = 210;
constexpr int kObjSimple = 100;
constexpr int kObjGeneral = 200;

/// One whitespace-separated word of the file and the line it is on.
struct Token {
  std::string_view text;
  int line;
};

/// A block: its '#' header line and the data lines that follow it up to a blank line or the next header.
struct Block {
  int header_line = 0;
  std::vector<std::string_view> header;  ///< words of the header line; header[0] starts with '#'
  std::vector<int> data_lines;           ///< 1-based numbers of its data lines
  int end_line = 0;                      ///< the line that ends it (blank line, next header, or last line)
  std::string_view keyword() const { return header[0]; }
};

std::vector<std::string_view> splitWords(std::string_view s) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\v' || s[i] == '\f')) ++i;
    std::size_t j = i;
    while (j < s.size() && !(s[j] == ' ' || s[j] == '\t' || s[j] == '\v' || s[j] == '\f')) ++j;
    if (j > i) words.push_back(s.substr(i, j - i));
    i = j;
  }
  return words;
}

std::string quoted(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string q(1, '\'');
  q.append(s.substr(0, kMax));
  if (s.size() > kMax) q.append("...");
  q.push_back('\'');
  return q;
}

bool isKeyword(std::string_view w) {
  static constexpr std::array<std::string_view, 8> kKeywords = {
      "#HierType", "#nVar", "#nObj", "#nCtr", "#ObjType", "#OBJECTIVE", "#SolGuess", "#Solution"};
  for (auto k : kKeywords)
    if (w == k) return true;
  return false;
}

/// A comment line: its first word is '#' alone ("# text"). '#Word' is a block header (or an error).
bool isCommentLine(std::string_view first_word) { return first_word == "#"; }

class Reader {
 public:
  Reader(std::istream& in, std::string name) : name_(std::move(name)) {
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines_.push_back(std::move(line));
    }
  }

  Hierarchy read(LexlsExtras* extras);

 private:
  [[noreturn]] void fail(int line, const std::string& message) const { throw FormatError(name_, line, message); }

  std::string_view text(int line) const { return lines_[static_cast<std::size_t>(line - 1)]; }
  int lastLine() const { return lines_.empty() ? 1 : static_cast<int>(lines_.size()); }

  void splitBlocks();
  std::vector<Token> tokens(const Block& b) const;
  double number(const Token& t, const std::string& what) const;
  int integer(const Token& t, const std::string& what) const;
  int singleInteger(const Block& b) const;
  std::vector<int> integerList(const Block& b, int count, const std::string& what) const;
  Eigen::VectorXd vectorBlock(const Block& b, int n) const;

  std::string name_;
  std::vector<std::string> lines_;
  std::vector<Block> blocks_;
  std::string comment_;
};

void Reader::splitBlocks() {
  const int count = static_cast<int>(lines_.size());
  int first = 1;
  if (count >= 1) {
    auto words = splitWords(lines_[0]);
    if (!words.empty() && words[0].front() == '#' && !isKeyword(words[0])) {
      std::string_view c = lines_[0];
      c.remove_prefix(c.find('#') + 1);
      while (!c.empty() && c.front() == ' ') c.remove_prefix(1);
      comment_ = std::string(c);
      first = 2;
    }
  }
  Block* open = nullptr;  // the block that data lines belong to (null after a blank line)
  for (int ln = first; ln <= count; ++ln) {
    auto words = splitWords(text(ln));
    if (words.empty()) {
      if (open) open->end_line = ln;
      open = nullptr;
      continue;
    }
    if (isCommentLine(words[0])) continue;  // "# ..." anywhere: a comment, belongs to no block
    if (words[0].front() == '#') {
      if (!isKeyword(words[0]))
        fail(ln, "expected a block header (#HierType, #nVar, #nObj, #nCtr, #ObjType, #OBJECTIVE k, #SolGuess or "
                 "#Solution), found " + quoted(words[0]));
      if (open) open->end_line = ln;
      blocks_.push_back(Block{ln, std::move(words), {}, ln});
      open = &blocks_.back();
      continue;
    }
    if (!open)
      fail(ln, "expected a block header line starting with '#' (data lines follow their header without blank "
               "lines), found " + quoted(words[0]));
    open->data_lines.push_back(ln);
    open->end_line = ln;
  }
  if (open) open->end_line = lastLine();
}

std::vector<Token> Reader::tokens(const Block& b) const {
  std::vector<Token> out;
  for (int ln : b.data_lines)
    for (auto w : splitWords(text(ln))) out.push_back(Token{w, ln});
  return out;
}

double Reader::number(const Token& t, const std::string& what) const {
  std::string_view s = t.text;
  if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  double value = 0.0;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, value);
  if (ec == std::errc::result_out_of_range)
    fail(t.line, "expected a double-precision number for " + what + ", found out-of-range " + quoted(t.text));
  if (ec != std::errc() || ptr != end) fail(t.line, "expected a number for " + what + ", found " + quoted(t.text));
  if (std::isnan(value)) fail(t.line, "expected a number for " + what + ", found NaN " + quoted(t.text));
  return value;
}

int Reader::integer(const Token& t, const std::string& what) const {
  std::string_view s = t.text;
  if (s.size() > 1 && s.front() == '+' && s[1] != '-') s.remove_prefix(1);
  int value = 0;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, value);
  if (ec != std::errc() || ptr != end) fail(t.line, "expected an integer for " + what + ", found " + quoted(t.text));
  return value;
}

int Reader::singleInteger(const Block& b) const {
  auto t = tokens(b);
  const std::string what(b.keyword());
  if (t.empty()) fail(b.header_line, "expected one integer after " + what + ", found an empty block");
  if (t.size() > 1) fail(t[1].line, "expected one integer after " + what + ", found more: " + quoted(t[1].text));
  return integer(t[0], what);
}

std::vector<int> Reader::integerList(const Block& b, int count, const std::string& what) const {
  auto t = tokens(b);
  const std::string key(b.keyword());
  if (static_cast<int>(t.size()) < count)
    fail(t.empty() ? b.header_line : t.back().line,
         "expected " + std::to_string(count) + " " + what + " in " + key + " (one per level, #nObj = " +
             std::to_string(count) + "), found " + std::to_string(t.size()));
  if (static_cast<int>(t.size()) > count)
    fail(t[static_cast<std::size_t>(count)].line,
         "expected " + std::to_string(count) + " " + what + " in " + key + " (one per level, #nObj = " +
             std::to_string(count) + "), found more: " + quoted(t[static_cast<std::size_t>(count)].text));
  std::vector<int> values;
  for (int k = 0; k < count; ++k)
    values.push_back(integer(t[static_cast<std::size_t>(k)], key + " of level " + std::to_string(k)));
  return values;
}

Eigen::VectorXd Reader::vectorBlock(const Block& b, int n) const {
  auto t = tokens(b);
  const std::string key(b.keyword());
  if (static_cast<int>(t.size()) != n) {
    const int line = static_cast<int>(t.size()) > n ? t[static_cast<std::size_t>(n)].line
                                                    : (t.empty() ? b.header_line : t.back().line);
    fail(line, "expected " + std::to_string(n) + " values in " + key + " (#nVar = " + std::to_string(n) +
                   "), found " + std::to_string(t.size()));
  }
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i)
    v[i] = number(t[static_cast<std::size_t>(i)], key + " entry " + std::to_string(i + 1));
  return v;
}

Hierarchy Reader::read(LexlsExtras* extras) {
  splitBlocks();

  // --- header fields (any order, each once), up to the first #OBJECTIVE ---
  static constexpr std::array<std::string_view, 5> kHeader = {"#HierType", "#nVar", "#nObj", "#nCtr", "#ObjType"};
  std::array<const Block*, 5> field{};
  std::size_t bi = 0;
  for (; bi < blocks_.size() && blocks_[bi].keyword() != "#OBJECTIVE"; ++bi) {
    const Block& b = blocks_[bi];
    std::size_t f = 0;
    while (f < kHeader.size() && kHeader[f] != b.keyword()) ++f;
    if (f == kHeader.size())
      fail(b.header_line, "expected a header field or '#OBJECTIVE 0', found " + quoted(b.keyword()) +
                              " (#SolGuess and #Solution follow the last #OBJECTIVE block)");
    if (field[f]) fail(b.header_line, "expected " + std::string(kHeader[f]) + " once, found it again (first on line " +
                                          std::to_string(field[f]->header_line) + ")");
    if (b.header.size() > 1)
      fail(b.header_line, "expected nothing after " + std::string(b.keyword()) + " on its line, found " +
                              quoted(b.header[1]));
    field[f] = &b;
  }
  const int body_line = bi < blocks_.size() ? blocks_[bi].header_line : lastLine();
  for (std::size_t f = 0; f < kHeader.size(); ++f)
    if (!field[f])
      fail(body_line, "expected header field " + std::string(kHeader[f]) + " before '#OBJECTIVE 0', found none");

  const int hier_type = singleInteger(*field[0]);
  if (hier_type != kHierEqualities && hier_type != kHierInequalities && hier_type != kHierInequalitiesWithActiveSet)
    fail(field[0]->data_lines.front(),
         "expected #HierType 100 (equalities), 200 (inequalities) or 210 (inequalities with active-set guess), "
         "found " + std::to_string(hier_type));
  const int n = singleInteger(*field[1]);
  if (n < 1) fail(field[1]->data_lines.front(), "expected #nVar ≥ 1, found " + std::to_string(n));
  const int p = singleInteger(*field[2]);
  if (p < 1) fail(field[2]->data_lines.front(), "expected #nObj ≥ 1, found " + std::to_string(p));
  const std::vector<int> rows = integerList(*field[3], p, "row counts");
  const std::vector<int> types = integerList(*field[4], p, "objective types");
  {
    const auto rt = tokens(*field[3]);
    const auto tt = tokens(*field[4]);
    for (int k = 0; k < p; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      if (rows[uk] < 0) fail(rt[uk].line, "expected a row count ≥ 0 for level " + std::to_string(k) + " in #nCtr, found " +
                                               std::to_string(rows[uk]));
      if (types[uk] != kObjSimple && types[uk] != kObjGeneral)
        fail(tt[uk].line, "expected objective type 100 (simple bounds) or 200 (general) for level " +
                              std::to_string(k) + " in #ObjType, found " + std::to_string(types[uk]));
      if (types[uk] == kObjSimple && k > 0)
        fail(tt[uk].line, "expected 200 (general) for level " + std::to_string(k) +
                              " in #ObjType (simple bounds are allowed on level 0 only), found 100");
    }
  }

  // --- storage sized exactly to the file, each level once its block has the rows and columns the header
  // declares: a header alone (#nVar 2000000000) must not decide how much memory is taken ---
  Hierarchy h;
  h.n = n;
  h.has_bounds = types[0] == kObjSimple;
  h.levels.resize(static_cast<std::size_t>(p - (h.has_bounds ? 1 : 0)));
  for (int k = h.has_bounds ? 1 : 0, g = 0; k < p; ++k, ++g)
    h.levels[static_cast<std::size_t>(g)].name = "objective " + std::to_string(k);

  // --- #OBJECTIVE blocks, in order ---
  const bool one_bound = hier_type == kHierEqualities;
  const bool with_as = hier_type == kHierInequalitiesWithActiveSet;
  for (int k = 0; k < p; ++k, ++bi) {
    const std::string expected = "'#OBJECTIVE " + std::to_string(k) + "'";
    if (bi >= blocks_.size()) fail(lastLine(), "expected " + expected + " (#nObj = " + std::to_string(p) + "), found end of file");
    const Block& b = blocks_[bi];
    if (b.keyword() != "#OBJECTIVE" || b.header.size() != 2 || b.header[1] != std::to_string(k)) {
      std::string found(text(b.header_line));
      fail(b.header_line, "expected " + expected + " (#nObj = " + std::to_string(p) + "), found " + quoted(found));
    }
    const bool simple = types[static_cast<std::size_t>(k)] == kObjSimple;
    const int m = rows[static_cast<std::size_t>(k)];
    const int got = static_cast<int>(b.data_lines.size());
    if (got < m)
      fail(b.end_line, "expected " + std::to_string(m) + " rows in " + expected + " (#nCtr), found " +
                           std::to_string(got) + " before the end of the block");
    if (got > m)
      fail(b.data_lines[static_cast<std::size_t>(m)],
           "expected " + std::to_string(m) + " rows in " + expected + " (#nCtr), found more");
    const int coeffs = simple ? 1 : n;
    // Wider than int: #nVar may be INT_MAX (the row then has fewer words, an error, not an overflow).
    const long long width = static_cast<long long>(coeffs) + (one_bound ? 1 : 2) + (with_as ? 1 : 0);
    const std::string layout = std::string(simple ? "index" : std::to_string(n) + " coefficients") +
                               (one_bound ? ", b" : ", lb, ub") + (with_as ? ", active-set code" : "");
    for (int i = 0; i < m; ++i) {
      const int ln = b.data_lines[static_cast<std::size_t>(i)];
      const std::size_t words = splitWords(text(ln)).size();
      if (static_cast<long long>(words) != width)
        fail(ln, "expected " + std::to_string(width) + " numbers on row " + std::to_string(i + 1) + " of " + expected +
                     " (" + layout + "), found " + std::to_string(words));
    }
    GeneralLevel* level = simple ? nullptr : &h.levels[static_cast<std::size_t>(k - (h.has_bounds ? 1 : 0))];
    if (simple) {
      h.bounds.reserve(m);
      h.bounds.count = m;
    } else {
      level->reserve(m, n);
      level->rows = m;
    }
    for (int i = 0; i < m; ++i) {
      const int ln = b.data_lines[static_cast<std::size_t>(i)];
      const auto words = splitWords(text(ln));
      auto tok = [&](int j) { return Token{words[static_cast<std::size_t>(j)], ln}; };
      const std::string row_name = "row " + std::to_string(i + 1) + " of " + expected;
      const double lb = number(tok(coeffs), (one_bound ? "b of " : "lb of ") + row_name);
      const double ub = one_bound ? lb : number(tok(coeffs + 1), "ub of " + row_name);
      if (lb == HUGE_VAL || ub == -HUGE_VAL || (one_bound && std::isinf(lb)))
        fail(ln, "expected finite bounds on " + row_name + " (or lb = -inf, ub = +inf), found lb = " +
                     std::string(words[static_cast<std::size_t>(coeffs)]) + ", ub = " +
                     std::string(words[static_cast<std::size_t>(coeffs + (one_bound ? 0 : 1))]));
      if (lb > ub)
        fail(ln, "expected lb ≤ ub on " + row_name + ", found lb = " + std::string(words[static_cast<std::size_t>(coeffs)]) +
                     " > ub = " + std::string(words[static_cast<std::size_t>(coeffs + 1)]));
      RowStatus status = lb == ub ? RowStatus::Equality : RowStatus::Inactive;
      if (with_as) {
        const int code = integer(tok(static_cast<int>(width - 1)), "the active-set code of " + row_name);
        if (code < 0 || code > 3)
          fail(ln, "expected active-set code 0 (inactive), 1 (lower), 2 (upper) or 3 (equality) on " + row_name +
                       ", found " + std::to_string(code));
        status = static_cast<RowStatus>(code);
      }
      if (simple) {
        const int idx = integer(tok(0), "the 1-based variable index of " + row_name);
        if (idx < 1 || idx > n)
          fail(ln, "expected a 1-based variable index in 1.." + std::to_string(n) + " on " + row_name + ", found " +
                       std::to_string(idx));
        h.bounds.index[static_cast<std::size_t>(i)] = idx - 1;
        h.bounds.lb[i] = lb;
        h.bounds.ub[i] = ub;
        h.bounds.status[static_cast<std::size_t>(i)] = status;
      } else {
        for (int j = 0; j < n; ++j) {
          const double a = number(tok(j), "coefficient " + std::to_string(j + 1) + " of " + row_name);
          if (std::isinf(a))
            fail(ln, "expected a finite coefficient " + std::to_string(j + 1) + " on " + row_name + ", found " +
                         quoted(words[static_cast<std::size_t>(j)]));
          level->A(i, j) = a;
        }
        level->lb[i] = lb;
        level->ub[i] = ub;
        level->status[static_cast<std::size_t>(i)] = status;
      }
    }
  }

  // --- optional #SolGuess / #Solution ---
  std::optional<Eigen::VectorXd> guess, solution;
  int guess_line = 0, solution_line = 0;
  for (; bi < blocks_.size(); ++bi) {
    const Block& b = blocks_[bi];
    const bool is_guess = b.keyword() == "#SolGuess";
    if (!is_guess && b.keyword() != "#Solution") {
      std::string found(text(b.header_line));
      fail(b.header_line, "expected '#SolGuess', '#Solution' or the end of the file after the " + std::to_string(p) +
                              " levels (#nObj = " + std::to_string(p) + "), found " + quoted(found));
    }
    int& seen = is_guess ? guess_line : solution_line;
    if (seen) fail(b.header_line, "expected " + std::string(b.keyword()) + " once, found it again (first on line " +
                                      std::to_string(seen) + ")");
    seen = b.header_line;
    if (b.header.size() > 1)
      fail(b.header_line, "expected nothing after " + std::string(b.keyword()) + " on its line, found " + quoted(b.header[1]));
    (is_guess ? guess : solution) = vectorBlock(b, n);
  }

  if (extras) {
    extras->hier_type = hier_type;
    extras->has_active_set = with_as;
    extras->sol_guess = std::move(guess);
    extras->solution = std::move(solution);
    extras->comment = comment_;
  }
  return h;
}

// --- writer ---

/// Shortest decimal form that reads back (std::from_chars) to the same double.
void put(std::ostream& out, double v) {
  std::array<char, 64> buf{};
  auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  (void)ec;  // 64 characters always suffice for a double
  out.write(buf.data(), ptr - buf.data());
}

RowStatus defaultStatus(double lb, double ub) { return lb == ub ? RowStatus::Equality : RowStatus::Inactive; }

}  // namespace

Hierarchy readLexls(std::istream& in, const std::string& source_name, LexlsExtras* extras) {
  Reader reader(in, source_name);
  return reader.read(extras);
}

namespace {

constexpr std::string_view kCyclePrefix = "# stride cycle ";

std::vector<std::string> fileLines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the file for reading");
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(std::move(line));
  return lines;
}

/// The cycle index of a `# stride cycle <index> ...` line, or nothing.
std::optional<long> cycleIndex(std::string_view line) {
  if (line.substr(0, kCyclePrefix.size()) != kCyclePrefix) return std::nullopt;
  line.remove_prefix(kCyclePrefix.size());
  long k = 0;
  auto [ptr, ec] = std::from_chars(line.data(), line.data() + line.size(), k);
  if (ec != std::errc() || (ptr != line.data() + line.size() && *ptr != ' ')) return std::nullopt;
  return k;
}

}  // namespace

std::vector<long> lexlsCycles(const std::string& path) {
  std::vector<long> cycles;
  for (const std::string& line : fileLines(path))
    if (auto k = cycleIndex(line)) cycles.push_back(*k);
  return cycles;
}

Hierarchy readLexlsCycle(const std::string& path, long cycle, LexlsExtras* extras) {
  const std::vector<std::string> lines = fileLines(path);
  std::size_t first = lines.size(), last = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    auto k = cycleIndex(lines[i]);
    if (!k) continue;
    if (first < lines.size()) { last = i; break; }
    if (*k == cycle) first = i;
  }
  if (first == lines.size())
    throw FormatError(path, 1, "expected a line '# stride cycle " + std::to_string(cycle) + " ...', found none");
  // Lines outside the cycle become blank, so the reader's line numbers are those of the file.
  std::string text;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > first && i < last) text += lines[i];
    text += '\n';
  }
  std::istringstream in(text);
  Hierarchy h = readLexls(in, path, extras);
  if (extras) extras->comment = lines[first].substr(2);
  return h;
}

Hierarchy readLexls(const std::string& path, LexlsExtras* extras) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the file for reading");
  return readLexls(in, path, extras);
}

void writeLexls(std::ostream& out, const Hierarchy& h, const Eigen::VectorXd* x_guess, const Eigen::VectorXd* solution) {
  if (x_guess && x_guess->size() != h.n)
    throw std::invalid_argument("writeLexls: x_guess has " + std::to_string(x_guess->size()) + " entries, expected n = " +
                                std::to_string(h.n));
  if (solution && solution->size() != h.n)
    throw std::invalid_argument("writeLexls: solution has " + std::to_string(solution->size()) +
                                " entries, expected n = " + std::to_string(h.n));
  bool all_equal = true, all_default = true;
  if (h.has_bounds)
    for (int i = 0; i < h.bounds.count; ++i) {
      all_equal = all_equal && h.bounds.lb[i] == h.bounds.ub[i];
      all_default = all_default && h.bounds.status[static_cast<std::size_t>(i)] == defaultStatus(h.bounds.lb[i], h.bounds.ub[i]);
    }
  for (std::size_t g = 0; g < h.levels.size(); ++g) {
    const auto& level = h.levels[g];
    for (int i = 0; i < level.rows; ++i) {
      if (!(level.weight[i] > 0.0))
        throw std::invalid_argument("writeLexls: level '" + level.name + "' row " + std::to_string(i) +
                                    " has weight " + std::to_string(level.weight[i]) + ", expected > 0");
      all_equal = all_equal && level.lb[i] == level.ub[i];
      all_default = all_default && level.status[static_cast<std::size_t>(i)] == defaultStatus(level.lb[i], level.ub[i]);
    }
  }
  const int hier_type = !all_default ? kHierInequalitiesWithActiveSet : (all_equal ? kHierEqualities : kHierInequalities);
  const bool one_bound = hier_type == kHierEqualities;
  const bool with_as = hier_type == kHierInequalitiesWithActiveSet;

  out << "# Exported by stride::hqp::writeLexls\n\n#HierType\n" << hier_type << "\n\n#nVar\n" << h.n
      << "\n\n#nObj\n" << h.levelCount() << "\n\n#nCtr\n";
  if (h.has_bounds) out << h.bounds.count << (h.levels.empty() ? "" : " ");
  for (std::size_t g = 0; g < h.levels.size(); ++g) out << h.levels[g].rows << (g + 1 < h.levels.size() ? " " : "");
  out << "\n\n#ObjType\n";
  if (h.has_bounds) out << kObjSimple << (h.levels.empty() ? "" : " ");
  for (std::size_t g = 0; g < h.levels.size(); ++g) out << kObjGeneral << (g + 1 < h.levels.size() ? " " : "");
  out << "\n";

  auto put_bound = [&](double b, double w) {
    put(out, std::isinf(b) ? std::copysign(kLexlsInfinity, b) : w == 1.0 ? b : w * b);
  };
  auto bounds_and_status = [&](double lb, double ub, RowStatus s, double w = 1.0) {
    out << ' ';
    put_bound(lb, w);
    if (!one_bound) {
      out << ' ';
      put_bound(ub, w);
    }
    if (with_as) out << ' ' << static_cast<int>(s);
    out << '\n';
  };
  int k = 0;
  if (h.has_bounds) {
    out << "\n#OBJECTIVE " << k++ << "\n";
    for (int i = 0; i < h.bounds.count; ++i) {
      out << ' ' << h.bounds.index[static_cast<std::size_t>(i)] + 1;
      bounds_and_status(h.bounds.lb[i], h.bounds.ub[i], h.bounds.status[static_cast<std::size_t>(i)]);
    }
  }
  for (const auto& level : h.levels) {
    out << "\n#OBJECTIVE " << k++ << "\n";
    for (int i = 0; i < level.rows; ++i) {
      const double w = level.weight[i];
      for (int j = 0; j < h.n; ++j) {
        out << ' ';
        put(out, w == 1.0 ? level.A(i, j) : w * level.A(i, j));
      }
      bounds_and_status(level.lb[i], level.ub[i], level.status[static_cast<std::size_t>(i)], w);
    }
  }
  auto vector_block = [&](const char* key, const Eigen::VectorXd& v) {
    out << "\n" << key << "\n";
    for (int i = 0; i < v.size(); ++i) {
      put(out, v[i]);
      out << '\n';
    }
  };
  if (x_guess) vector_block("#SolGuess", *x_guess);
  if (solution) vector_block("#Solution", *solution);
}

void writeLexls(const std::string& path, const Hierarchy& h, const Eigen::VectorXd* x_guess,
                const Eigen::VectorXd* solution) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open the file for writing");
  writeLexls(out, h, x_guess, solution);
  out.flush();
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace stride::hqp
