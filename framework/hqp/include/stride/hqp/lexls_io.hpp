/// \file
/// Reading and writing hierarchies in the LexLS text format (the test-problem files of LexLS).
///
/// The format is line oriented, with blocks separated by blank lines:
///
///   # any comment                          comment line: '#' alone as its first word ("# text", "#"),
///                                          allowed on any line (it belongs to no block); the first line
///                                          may also be a comment in the form "#text" (no space)
///   #HierType   100 | 200 | 210            equalities | inequalities | inequalities + active-set guess
///   #nVar       n                          number of variables
///   #nObj       p                          number of levels (objectives), including a simple-bound level
///   #nCtr       m_0 ... m_{p-1}            rows per level
///   #ObjType    t_0 ... t_{p-1}            100 = simple bounds (level 0 only), 200 = general rows
///   #OBJECTIVE k                           one block per level, k = 0 .. p-1 in order, one row per line:
///       simple bound:  idx lb ub [as]      idx is 1-BASED (idx ∈ 1..n)
///       general row:   a_1 .. a_n lb ub [as]
///     HierType 100 has a single value b (lb = ub = b) in place of "lb ub"; `as` is present only for
///     HierType 210: 0 inactive, 1 lower bound active, 2 upper bound active, 3 equality.
///   #SolGuess   n values (optional)        an x guess
///   #Solution   n values (optional)        a reference solution
///
/// A first word that starts with '#' followed by a letter (any line but the first) must be one of the
/// keywords above: a misspelt header such as `#HierTyp` is an error, not a comment.
///
/// Multi-cycle dumps (framework/core's Controller::setProblemDump) hold one problem per control cycle,
/// each preceded by the comment line `# stride cycle <index> t=<time> status=<status>`;
/// readLexlsCycle() reads one of them.
///
/// The five header blocks may come in any order, each once, before `#OBJECTIVE 0`; `#SolGuess` and
/// `#Solution` (each at most once, in any order) follow the last level. Each value block holds its
/// numbers on one or more lines; each `#OBJECTIVE` row is exactly one line.
#pragma once

#include <stride/hqp/hierarchy.hpp>

#include <Eigen/Core>

#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace stride::hqp {

/// A malformed hierarchy file. what() reads "file:line: expected ..., found ...".
class FormatError : public std::runtime_error {
 public:
  FormatError(const std::string& file, int line, const std::string& message)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " + message), file_(file), line_(line) {}
  /// Name of the file (or stream) that was read.
  const std::string& file() const { return file_; }
  /// 1-based line number the error refers to.
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

/// Written in place of an infinite bound (writeLexls).
inline constexpr double kLexlsInfinity = 1e12;

/// What a LexLS file carries besides the hierarchy itself.
struct LexlsExtras {
  int hier_type = 0;                         ///< the #HierType value: 100, 200 or 210
  bool has_active_set = false;               ///< HierType 210: the row statuses are an active-set guess
  std::optional<Eigen::VectorXd> sol_guess;  ///< #SolGuess (size n) when present
  std::optional<Eigen::VectorXd> solution;   ///< #Solution (size n) when present
  std::string comment;                       ///< the comment first line ("" when absent), without '#'
};

/// Reads the LexLS file at `path` into a Hierarchy whose storage is reserved to exactly the file's sizes
/// (capacity = rows in use, n = #nVar columns). Level 0 becomes `bounds` when its #ObjType is 100.
/// Row statuses: the file's `as` codes for HierType 210; otherwise Equality when lb == ub, else Inactive.
/// Weights are 1. Simple-bound indices are converted to 0-based.
/// Throws FormatError ("path:line: expected ..., found ...") on any malformed content, including an index
/// out of 1..n, lb > ub, a NaN, an infinite coefficient, and std::runtime_error when the file cannot be opened.
/// `extras` (may be null) receives the header type, the optional vectors and the comment.
Hierarchy readLexls(const std::string& path, LexlsExtras* extras = nullptr);

/// As readLexls(path, extras), reading from a stream; `source_name` names it in error messages.
Hierarchy readLexls(std::istream& in, const std::string& source_name, LexlsExtras* extras = nullptr);

/// Indices of the cycles of a multi-cycle dump at `path` (its `# stride cycle <index>` lines, in file
/// order); empty for a file holding a single problem without such a line.
/// Throws std::runtime_error when the file cannot be opened.
std::vector<long> lexlsCycles(const std::string& path);

/// Reads the problem of cycle `cycle` of a multi-cycle dump: the lines from its `# stride cycle <cycle>`
/// line up to the next such line (error messages keep the line numbers of the whole file).
/// `extras->comment` is that cycle line without the leading "# ".
/// Throws FormatError naming the file when no cycle has that index, otherwise as readLexls().
Hierarchy readLexlsCycle(const std::string& path, long cycle, LexlsExtras* extras = nullptr);

/// Writes h (the n columns and the rows in use) in the LexLS format. Every number is written in the
/// shortest form that reads back to the identical double, so writeLexls → readLexls reproduces the data
/// bit for bit (infinite bounds aside, see below). HierType: 210 when some row status differs from the default (Equality iff lb == ub, else
/// Inactive) — the statuses are then written as `as`; otherwise 100 when every row and bound has
/// lb == ub, else 200.
/// An infinite bound is written as ±kLexlsInfinity: LexLS reads numbers with `operator>>`, which takes no
/// `inf`, and its own files (test_01.dat) say "no bound" with 1e12; it reads back as ±1e12, which no
/// solution reaches, so the solve of the file is the solve of h. Every finite number is exact.
/// Row weights w ≠ 1 are folded into the rows: w·a_i, w·lb_i, w·ub_i (the bounds apply to the unweighted
/// row and the weight scales its violation, as in hierarchy.hpp and solver.hpp); they must be positive. `x_guess` and `solution` (may be null; size h.n)
/// become #SolGuess and #Solution.
/// Throws std::invalid_argument when a weight is not positive or a vector has the wrong size.
void writeLexls(std::ostream& out, const Hierarchy& h, const Eigen::VectorXd* x_guess = nullptr,
                const Eigen::VectorXd* solution = nullptr);

/// As writeLexls(out, ...), to the file at `path`; throws std::runtime_error when it cannot be written.
void writeLexls(const std::string& path, const Hierarchy& h, const Eigen::VectorXd* x_guess = nullptr,
                const Eigen::VectorXd* solution = nullptr);

}  // namespace stride::hqp
