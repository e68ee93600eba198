// .pomdp reader and writer. The reader tokenizes the whole file (':' is a
// token of its own, '#' starts a comment), keeps each token's line for error
// messages, and logs every T and O write sparsely: a single entry appends one
// (row, column, p); a row or matrix write first marks its rows as reset (all
// earlier writes to them dropped) and appends only its nonzeros. At the end the
// log is bucketed by row and the last write of each (row, column) wins, so
// memory is proportional to the entries written plus |S|·|A| (issue 10: the
// dense tables took 9.4 GB for a 20,000-state identity model). R entries are
// kept as given and reduced at the end, also without dense |S|·|O| scratch.
#include "planner/atomic_file.h"
#include "planner/pomdp_file.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace efsim::planner {

namespace {

struct Token {
  std::string text;
  int line;
};

std::vector<Token> tokenize(const std::string& text) {
  std::vector<Token> out;
  int line = 1;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') { ++line; ++i; continue; }
    if (c == '#') { while (i < text.size() && text[i] != '\n') ++i; continue; }
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') { ++i; continue; }
    if (c == ':') { out.push_back({":", line}); ++i; continue; }
    std::size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) && text[j] != ':' &&
           text[j] != '#')
      ++j;
    out.push_back({text.substr(i, j - i), line});
    i = j;
  }
  return out;
}

// A token as it may appear in a message: printable ASCII as is, anything else
// (binary garbage, control bytes) as \xHH, and cut after 40 characters so a
// megabyte-long token does not flood the terminal.
std::string shown(const std::string& t) {
  std::string out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i == 40) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(t[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
    }
  }
  return out;
}

bool parse_double(const std::string& s, double& v) {
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  const auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e;
}

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string short_num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// One write to T or O: row = a·|S| + s (T: s, O: s'), column s' or o.
struct Write {
  std::uint32_t row;
  std::int32_t col;
  double p;
};

// One family (T or O) of sparse writes in file order.
struct WriteLog {
  std::vector<Write> log;
  std::vector<std::uint32_t> reset;  // per row: log size at its last row write (earlier writes dropped)
  std::vector<int> line;             // per row: line of the last write, 0 = never
};

struct REntry {
  int a, s, n, o;  // -1 = wildcard
  double value;
};

class Parser {
 public:
  Parser(const std::string& text, std::string name, std::vector<std::string>* notes)
      : name_(std::move(name)), tok_(tokenize(text)), notes_(notes) {
    int last = 1;
    for (char c : text) last += c == '\n';
    eof_line_ = last;
  }

  Pomdp run() {
    while (pos_ < tok_.size()) statement();
    return finish();
  }

 private:
  std::string name_;
  std::vector<Token> tok_;
  std::size_t pos_ = 0;
  int eof_line_ = 1;

  bool have_discount_ = false, cost_ = false;
  double discount_ = 0;
  std::vector<std::string> names_[3];  // states, actions, observations
  std::unordered_map<std::string, int> lookup_[3];
  bool declared_[3] = {false, false, false};
  std::vector<double> start_;
  bool preamble_done_ = false;
  WriteLog T_, O_;
  std::vector<REntry> R_;
  std::vector<std::string>* notes_ = nullptr;
  int renormalized_[3] = {0, 0, 0};  // T rows, O rows, start
  std::string first_renormalized_[3];

  static constexpr std::size_t kMaxElements = kPomdpMaxElements, kMaxRows = kPomdpMaxRows,
                               kMaxWrites = kPomdpMaxWrites;
  static constexpr double kSumTolerance = kPomdpSumTolerance;

  enum Kind { kState = 0, kAction = 1, kObs = 2 };
  static constexpr const char* kKindName[3] = {"state", "action", "observation"};
  static constexpr const char* kKindPlural[3] = {"states", "actions", "observations"};

  [[noreturn]] void fail(int line, const std::string& msg) const {
    throw std::runtime_error(name_ + ":" + std::to_string(line) + ": " + msg);
  }
  int line_here() const { return pos_ < tok_.size() ? tok_[pos_].line : eof_line_; }
  bool at_end() const { return pos_ >= tok_.size(); }
  const Token& peek() const { return tok_[pos_]; }

  std::size_t S() const { return names_[kState].size(); }
  std::size_t A() const { return names_[kAction].size(); }
  std::size_t O() const { return names_[kObs].size(); }

  static bool is_keyword(const std::string& s) {
    return s == "discount" || s == "values" || s == "states" || s == "actions" ||
           s == "observations" || s == "start" || s == "T" || s == "O" || s == "R" || s == "E";
  }
  // A statement starts here: a keyword followed by ':' (or `start include|exclude`).
  bool statement_starts(std::size_t p) const {
    if (p >= tok_.size() || !is_keyword(tok_[p].text)) return false;
    if (p + 1 < tok_.size() && tok_[p + 1].text == ":") return true;
    return tok_[p].text == "start" && p + 2 < tok_.size() &&
           (tok_[p + 1].text == "include" || tok_[p + 1].text == "exclude") &&
           tok_[p + 2].text == ":";
  }

  void expect_colon(const char* after) {
    if (at_end() || peek().text != ":")
      fail(line_here(), std::string("expected ':' after '") + after + "'");
    ++pos_;
  }

  // Tokens up to the next statement.
  std::vector<Token> operands() {
    std::vector<Token> out;
    while (!at_end() && !statement_starts(pos_)) {
      if (tok_[pos_].text == ":") {
        if (out.empty()) fail(tok_[pos_].line, "unexpected ':'");
        fail(out.back().line, "unknown keyword '" + shown(out.back().text) + "'");
      }
      out.push_back(tok_[pos_++]);
    }
    return out;
  }

  double number(const Token& t) const {
    double v;
    if (!parse_double(t.text, v) || !std::isfinite(v)) fail(t.line, "bad number '" + shown(t.text) + "'");
    return v;
  }
  double probability(const Token& t) const {
    const double v = number(t);
    if (v < 0 || v > 1) fail(t.line, "probability " + shown(t.text) + " outside [0,1]");
    return v;
  }

  // A run of digits as a number; too large is an error at its line (std::stoul
  // would throw a bare "stoul").
  unsigned long count(const Token& t) const {
    unsigned long v = 0;
    const auto r = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
    if (r.ec != std::errc() || r.ptr != t.text.data() + t.text.size())
      fail(t.line, "number '" + shown(t.text) + "' is too large");
    return v;
  }

  // A name, index or '*' (-1) of the given kind.
  int element(Kind k, const Token& t) const {
    if (t.text == "*") return -1;
    const auto it = lookup_[k].find(t.text);
    if (it != lookup_[k].end()) return it->second;
    if (all_digits(t.text)) {
      const unsigned long v = count(t);
      if (v < names_[k].size()) return static_cast<int>(v);
      fail(t.line, std::string(kKindName[k]) + " index " + t.text + " out of range (" +
                       std::to_string(names_[k].size()) + " " + kKindPlural[k] + ")");
    }
    fail(t.line, std::string("unknown ") + kKindName[k] + " '" + shown(t.text) + "'");
  }

  // Reads the element of an entry's header: "a", then ": s", ...
  const Token& next_token(const char* what) {
    if (at_end() || statement_starts(pos_) || peek().text == ":")
      fail(line_here(), std::string("missing ") + what);
    return tok_[pos_++];
  }

  void declare(Kind k, const std::vector<Token>& ops, int line) {
    if (declared_[k]) fail(line, std::string(kKindPlural[k]) + " declared twice");
    if (ops.empty()) fail(line, std::string(kKindPlural[k]) + ": want a count or names");
    if (ops.size() > 1 && all_digits(ops[0].text))
      fail(ops[1].line, std::string(kKindPlural[k]) + ": unexpected '" + shown(ops[1].text) + "' after the count");
    if (ops.size() == 1 && all_digits(ops[0].text)) {
      const unsigned long n = count(ops[0]);
      if (n == 0) fail(ops[0].line, std::string(kKindPlural[k]) + ": count must be > 0");
      if (n > kMaxElements)
        fail(ops[0].line, std::string(kKindPlural[k]) + ": " + ops[0].text + " is more than the limit of " +
                              std::to_string(kMaxElements));
      for (unsigned long i = 0; i < n; ++i) names_[k].push_back(std::to_string(i));
    } else {
      for (const Token& t : ops) {
        double num;
        if (t.text == "*" || parse_double(t.text, num))
          fail(t.line, std::string(kKindPlural[k]) + ": want a count or names, got '" + shown(t.text) + "'");
        if (!lookup_[k].emplace(t.text, static_cast<int>(names_[k].size())).second)
          fail(t.line, std::string("duplicate ") + kKindName[k] + " '" + shown(t.text) + "'");
        names_[k].push_back(t.text);
      }
      if (names_[k].size() > kMaxElements)
        fail(line, std::string(kKindPlural[k]) + ": " + std::to_string(names_[k].size()) +
                       " names, more than the limit of " + std::to_string(kMaxElements));
    }
    declared_[k] = true;
  }

  void need_preamble(int line) {
    if (preamble_done_) return;
    for (int k = 0; k < 3; ++k)
      if (!declared_[k])
        fail(line, std::string(kKindPlural[k]) + " must be declared before this line");
    if (!have_discount_) fail(line, "discount must be declared before this line");
    if (S() * A() > kMaxRows)
      fail(line, std::to_string(S()) + " states x " + std::to_string(A()) + " actions = " +
                     std::to_string(S() * A()) + " rows, more than the limit of " +
                     std::to_string(kMaxRows));
    for (WriteLog* w : {&T_, &O_}) {
      w->reset.assign(A() * S(), 0);
      w->line.assign(A() * S(), 0);
    }
    preamble_done_ = true;
  }

  void statement() {
    const Token kw = tok_[pos_];
    if (!statement_starts(pos_)) {
      if (is_keyword(kw.text)) fail(kw.line, "expected ':' after '" + shown(kw.text) + "'");
      fail(kw.line, "unexpected '" + shown(kw.text) + "' (want discount, values, states, actions, "
                    "observations, start, T, O or R)");
    }
    ++pos_;
    const int line = kw.line;
    if (kw.text == "start" && (peek().text == "include" || peek().text == "exclude")) {
      const bool include = peek().text == "include";
      ++pos_;
      expect_colon("start include/exclude");
      start_list(include, operands(), line);
      return;
    }
    expect_colon(kw.text.c_str());
    if (kw.text == "discount") {
      const auto ops = operands();
      if (ops.size() != 1) fail(line, "discount: want one number");
      discount_ = number(ops[0]);
      if (discount_ < 0 || discount_ > 1) fail(ops[0].line, "discount " + shown(ops[0].text) + " outside [0,1]");
      have_discount_ = true;
    } else if (kw.text == "values") {
      const auto ops = operands();
      if (ops.size() != 1 || (ops[0].text != "reward" && ops[0].text != "cost"))
        fail(line, "values: want 'reward' or 'cost'");
      cost_ = ops[0].text == "cost";
    } else if (kw.text == "states") {
      declare(kState, operands(), line);
    } else if (kw.text == "actions") {
      declare(kAction, operands(), line);
    } else if (kw.text == "observations") {
      declare(kObs, operands(), line);
    } else if (kw.text == "start") {
      start_vector(operands(), line);
    } else if (kw.text == "T") {
      need_preamble(line);
      transition(line);
    } else if (kw.text == "O") {
      need_preamble(line);
      observation(line);
    } else if (kw.text == "R") {
      need_preamble(line);
      reward(line);
    } else {
      fail(line, "'" + kw.text + ":' entries are not supported");
    }
  }

  void start_vector(const std::vector<Token>& ops, int line) {
    if (!declared_[kState]) fail(line, "states must be declared before start");
    if (ops.size() == 1 && ops[0].text == "uniform") { start_.clear(); return; }
    double dummy;
    if (ops.size() == 1 && S() != 1 && (all_digits(ops[0].text) || !parse_double(ops[0].text, dummy))) {
      // one state, by name or index
      const int s = element(kState, ops[0]);
      if (s < 0) { start_.clear(); return; }
      start_.assign(S(), 0.0);
      start_[static_cast<std::size_t>(s)] = 1;
      return;
    }
    if (ops.size() != S())
      fail(line, "start: want " + std::to_string(S()) + " probabilities, got " + std::to_string(ops.size()));
    start_.clear();
    double sum = 0;
    for (const Token& t : ops) sum += start_.emplace_back(probability(t));
    if (std::abs(sum - 1) > kSumTolerance)
      fail(line, "start: sums to " + short_num(sum) + " (want 1 within " + short_num(kSumTolerance) + ")");
    if (std::abs(sum - 1) > 1e-9) {  // within 1e-9 is kept as written (bit-exact round trips)
      for (double& v : start_) v /= sum;
      note(2, name_ + ":" + std::to_string(line) + ": start: sums to " + short_num(sum));
    }
  }

  void start_list(bool include, const std::vector<Token>& ops, int line) {
    if (!declared_[kState]) fail(line, "states must be declared before start");
    if (ops.empty()) fail(line, "start: want at least one state");
    std::vector<char> listed(S(), 0);
    for (const Token& t : ops) {
      const int s = element(kState, t);
      if (s < 0) std::fill(listed.begin(), listed.end(), 1);
      else listed[static_cast<std::size_t>(s)] = 1;
    }
    std::size_t n = 0;
    for (char c : listed) n += (c != 0) == include;
    if (n == 0) fail(line, "start: no state left");
    start_.assign(S(), 0.0);
    for (std::size_t s = 0; s < S(); ++s)
      if ((listed[s] != 0) == include) start_[s] = 1.0 / static_cast<double>(n);
  }

  static std::vector<int> range(int v, std::size_t n) {
    std::vector<int> r;
    if (v >= 0) r.push_back(v);
    else for (std::size_t i = 0; i < n; ++i) r.push_back(static_cast<int>(i));
    return r;
  }

  // The operands of a row or matrix write: numbers, `uniform`, or (square
  // matrices only) `identity`, as the nonzeros of each of `rows` rows.
  struct Block {
    enum Kind { kNumbers, kUniform, kIdentity } kind = kNumbers;
    std::vector<double> values;  // rows x cols when kNumbers
  };
  Block prob_block(const char* what, std::size_t rows, std::size_t cols, int line, bool allow_identity) {
    const auto ops = operands();
    for (const Token& t : ops)
      if (t.text == "reset")
        fail(t.line, std::string(what) + ": 'reset' (return to the start belief) is not supported");
    Block b;
    if (ops.size() == 1 && ops[0].text == "uniform") {
      b.kind = Block::kUniform;
      return b;
    }
    if (ops.size() == 1 && ops[0].text == "identity") {
      if (!allow_identity || rows != cols) fail(ops[0].line, std::string(what) + ": 'identity' needs a square matrix");
      b.kind = Block::kIdentity;
      return b;
    }
    if (ops.size() != rows * cols)
      fail(ops.empty() ? line : ops.back().line,
           std::string(what) + ": want " + std::to_string(rows * cols) + " probabilities, got " +
               std::to_string(ops.size()));
    b.values.resize(ops.size());
    for (std::size_t i = 0; i < ops.size(); ++i) b.values[i] = probability(ops[i]);
    return b;
  }

  // Refuses a write that would take the log past kMaxWrites, before it is made.
  void reserve_writes(const char* what, WriteLog& w, std::size_t rows, std::size_t per_row, int line) {
    const std::size_t room = kMaxWrites - w.log.size();
    if (per_row != 0 && rows > room / per_row)
      fail(line, std::string(what) + ": this entry writes " + std::to_string(rows) + " x " +
                     std::to_string(per_row) + " probabilities, more than the limit of " +
                     std::to_string(kMaxWrites) + " written per matrix family");
  }

  // Starts row `row` afresh (a row or matrix write replaces everything before it).
  void reset_row(WriteLog& w, std::size_t row, int line) {
    w.reset[row] = static_cast<std::uint32_t>(w.log.size());
    w.line[row] = line;
  }

  void write_rows(const char* what, WriteLog& w, const std::vector<int>& actions, const std::vector<int>& rows,
                  std::size_t cols, const Block& b, std::size_t block_row0, int line) {
    // Count before writing, so a wildcard expansion past the limit is refused
    // before it takes the memory.
    const std::size_t n_rows = actions.size() * rows.size();
    if (b.kind == Block::kUniform) {
      reserve_writes(what, w, n_rows, cols, line);
    } else if (b.kind == Block::kIdentity) {
      reserve_writes(what, w, n_rows, 1, line);
    } else {
      std::size_t nz = 0;
      for (double v : b.values) nz += v != 0;
      if (block_row0 == kWholeMatrix) reserve_writes(what, w, actions.size(), nz, line);
      else reserve_writes(what, w, n_rows, nz, line);
    }
    for (int aa : actions)
      for (int rr : rows) {
        const std::size_t row = static_cast<std::size_t>(aa) * S() + static_cast<std::size_t>(rr);
        reset_row(w, row, line);
        const auto r32 = static_cast<std::uint32_t>(row);
        if (b.kind == Block::kUniform) {
          for (std::size_t c = 0; c < cols; ++c)
            w.log.push_back({r32, static_cast<std::int32_t>(c), 1.0 / static_cast<double>(cols)});
        } else if (b.kind == Block::kIdentity) {
          w.log.push_back({r32, rr, 1.0});
        } else {
          const std::size_t br = block_row0 == kWholeMatrix ? static_cast<std::size_t>(rr) : 0;
          for (std::size_t c = 0; c < cols; ++c)
            if (const double v = b.values[br * cols + c]; v != 0)
              w.log.push_back({r32, static_cast<std::int32_t>(c), v});
        }
      }
  }

  static constexpr std::size_t kWholeMatrix = static_cast<std::size_t>(-1);

  void matrix_entry(const char* what, Kind row_kind, Kind col_kind, WriteLog& w, int line) {
    const std::size_t cols = names_[col_kind].size();
    const int a = element(kAction, next_token("action"));
    if (at_end() || peek().text != ":") {  // whole matrix
      const Block b = prob_block(what, S(), cols, line, true);
      write_rows(what, w, range(a, A()), range(-1, S()), cols, b, kWholeMatrix, line);
      return;
    }
    ++pos_;
    const int r = element(row_kind, next_token(kKindName[row_kind]));
    if (at_end() || peek().text != ":") {  // one row
      const Block b = prob_block(what, 1, cols, line, false);
      write_rows(what, w, range(a, A()), range(r, S()), cols, b, 0, line);
      return;
    }
    ++pos_;
    const int c = element(col_kind, next_token(kKindName[col_kind]));
    const auto ops = operands();
    if (ops.size() != 1)
      fail(line, std::string(what) + ": want one probability after the entry, got " + std::to_string(ops.size()));
    const double p = probability(ops[0]);
    if (c < 0) {  // every column: the same as a row write
      Block b;
      b.values.assign(cols, p);
      write_rows(what, w, range(a, A()), range(r, S()), cols, b, 0, line);
      return;
    }
    const std::vector<int> actions = range(a, A()), rows = range(r, S());
    reserve_writes(what, w, actions.size(), rows.size(), line);
    for (int aa : actions)
      for (int rr : rows) {
        const std::size_t row = static_cast<std::size_t>(aa) * S() + static_cast<std::size_t>(rr);
        w.log.push_back({static_cast<std::uint32_t>(row), c, p});
        w.line[row] = line;
      }
  }

  void transition(int line) { matrix_entry("T", kState, kState, T_, line); }
  void observation(int line) { matrix_entry("O", kState, kObs, O_, line); }

  void reward(int line) {
    const int a = element(kAction, next_token("action"));
    expect_colon("R: action");
    const int s = element(kState, next_token("state"));
    if (at_end() || peek().text != ":") {  // |S| x |O| values
      const auto ops = operands();
      if (ops.size() != S() * O())
        fail(line, "R: want " + std::to_string(S() * O()) + " values, got " + std::to_string(ops.size()));
      for (std::size_t i = 0; i < ops.size(); ++i)
        R_.push_back({a, s, static_cast<int>(i / O()), static_cast<int>(i % O()), number(ops[i])});
      return;
    }
    ++pos_;
    const int n = element(kState, next_token("next state"));
    if (at_end() || peek().text != ":") {  // |O| values
      const auto ops = operands();
      if (ops.size() != O())
        fail(line, "R: want " + std::to_string(O()) + " values, got " + std::to_string(ops.size()));
      for (std::size_t i = 0; i < ops.size(); ++i) R_.push_back({a, s, n, static_cast<int>(i), number(ops[i])});
      return;
    }
    ++pos_;
    const int o = element(kObs, next_token("observation"));
    const auto ops = operands();
    if (ops.size() != 1) fail(line, "R: want one value after the entry, got " + std::to_string(ops.size()));
    R_.push_back({a, s, n, o, number(ops[0])});
  }

  void note(int family, const std::string& first) {
    if (renormalized_[family]++ == 0) first_renormalized_[family] = first;
  }

  // The final rows of one family: per action, the last write of each
  // (row, column) after the row's last reset, zeros dropped, columns sorted.
  // Rows whose sum is within kSumTolerance of 1 are renormalized (the
  // Cassandra reference parser accepts 1e-5); further off is an error at the
  // line of the row's last write.
  std::vector<SparseRows> build_rows(const char* what, WriteLog& w, int family) {
    const std::size_t n_rows = A() * S();
    // Counting sort of the log by row, keeping file order within a row.
    std::vector<std::uint32_t> first(n_rows + 1, 0);
    for (const Write& e : w.log) ++first[e.row + 1];
    for (std::size_t r = 0; r < n_rows; ++r) first[r + 1] += first[r];
    std::vector<std::uint32_t> order(w.log.size());
    {
      std::vector<std::uint32_t> next(first.begin(), first.end() - 1);
      for (std::size_t i = 0; i < w.log.size(); ++i) order[next[w.log[i].row]++] = static_cast<std::uint32_t>(i);
    }
    std::vector<SparseRows> out(A());
    std::vector<std::pair<std::int32_t, std::uint32_t>> cols;  // (column, log index)
    for (std::size_t a = 0; a < A(); ++a) {
      SparseRows& m = out[a];
      m.row_start.reserve(S() + 1);
      m.row_start.push_back(0);
      for (std::size_t s = 0; s < S(); ++s) {
        const std::size_t row = a * S() + s;
        cols.clear();
        for (std::uint32_t k = first[row]; k < first[row + 1]; ++k)
          if (order[k] >= w.reset[row]) cols.emplace_back(w.log[order[k]].col, order[k]);
        std::sort(cols.begin(), cols.end());
        const std::size_t begin = m.entries.size();
        double sum = 0;
        for (std::size_t k = 0; k < cols.size(); ++k) {
          if (k + 1 < cols.size() && cols[k + 1].first == cols[k].first) continue;  // a later write wins
          const double p = w.log[cols[k].second].p;
          if (p == 0) continue;
          m.entries.push_back({cols[k].first, p});
          sum += p;
        }
        if (std::abs(sum - 1) > 1e-9) {
          const int line = w.line[row];
          const std::string where = std::string(what) + ": action " + std::to_string(a) + " (" +
                                    names_[kAction][a] + "), state " + std::to_string(s) + " (" +
                                    names_[kState][s] + ")";
          if (line == 0) fail(eof_line_, where + ": row never given");
          if (std::abs(sum - 1) > kSumTolerance)
            fail(line, where + ": row sums to " + short_num(sum) + " (want 1 within " + short_num(kSumTolerance) + ")");
          for (std::size_t k = begin; k < m.entries.size(); ++k) m.entries[k].p /= sum;
          note(family, name_ + ":" + std::to_string(line) + ": " + where + ": row sums to " + short_num(sum));
        }
        if (m.entries.size() > static_cast<std::size_t>(INT32_MAX)) fail(w.line[row], "too many entries");
        m.row_start.push_back(static_cast<std::int32_t>(m.entries.size()));
      }
    }
    w.log.clear();
    w.log.shrink_to_fit();
    return out;
  }

  Pomdp finish() {
    need_preamble(eof_line_);
    Pomdp m;
    m.T = build_rows("T", T_, 0);
    m.Z = build_rows("O", O_, 1);
    m.state_names = names_[kState];
    m.action_names = names_[kAction];
    m.observation_names = names_[kObs];
    m.discount = discount_;
    m.start = start_;
    m.R = expected_rewards(m);
    if (cost_)
      for (double& r : m.R) r = -r;
    try {
      m.validate();
    } catch (const std::exception& e) {
      fail(eof_line_, e.what());
    }
    if (notes_) {
      static constexpr const char* kWhat[3] = {"T rows", "O rows", "start"};
      for (int f = 0; f < 3; ++f)
        if (renormalized_[f] > 0)
          notes_->push_back(first_renormalized_[f] + "; renormalized" +
                            (f < 2 ? " (" + std::to_string(renormalized_[f]) + " " + kWhat[f] + " in all)"
                                   : std::string()));
    }
    return m;
  }

  // The last entries of one group of R entries, by what they cover: every
  // (s', o), one s', one o, or one (s', o). Values are entry index + 1 (0 = none),
  // so the entry written last wins by a max.
  struct LastEntries {
    std::uint32_t all = 0, partial = 0;  // partial: the latest entry that is not `all`
    std::unordered_map<std::uint64_t, std::uint32_t> at_n, at_o, at_no;
  };
  void add_entry(LastEntries& l, std::uint32_t k) const {
    const REntry& e = R_[k];
    const std::uint32_t v = k + 1;
    if (e.n < 0 && e.o < 0) {
      l.all = std::max(l.all, v);
      return;
    }
    l.partial = std::max(l.partial, v);
    if (e.o < 0) l.at_n[static_cast<std::uint64_t>(e.n)] = v;
    else if (e.n < 0) l.at_o[static_cast<std::uint64_t>(e.o)] = v;
    else l.at_no[static_cast<std::uint64_t>(e.n) * O() + static_cast<std::uint64_t>(e.o)] = v;
  }
  static std::uint32_t last_of(const LastEntries& l, std::uint64_t n, std::uint64_t o, std::uint64_t no) {
    std::uint32_t best = l.all;
    if (const auto f = l.at_n.find(n); f != l.at_n.end()) best = std::max(best, f->second);
    if (const auto f = l.at_o.find(o); f != l.at_o.end()) best = std::max(best, f->second);
    if (const auto f = l.at_no.find(no); f != l.at_no.end()) best = std::max(best, f->second);
    return best;
  }

  // R(s,a) = Σ_{s'} T Σ_o Z R(s,a,s',o), where R(s,a,s',o) is the last entry
  // matching it (0 when none). Entries are grouped by how they name (a, s):
  // (a, s), (a, *), (*, s), (*, *); the groups shared by many rows are indexed
  // once, so time and memory stay proportional to the entries plus the rows'
  // supports however many wildcard entries a file has (no dense |S|·|O| scratch).
  std::vector<double> expected_rewards(const Pomdp& m) const {
    std::unordered_map<std::uint64_t, LastEntries> exact;  // a*S+s
    std::vector<LastEntries> by_a(A());
    std::unordered_map<std::uint64_t, LastEntries> by_s;
    LastEntries any;
    for (std::size_t i = 0; i < R_.size(); ++i) {
      const REntry& e = R_[i];
      const auto k = static_cast<std::uint32_t>(i);
      if (e.a >= 0 && e.s >= 0) add_entry(exact[static_cast<std::uint64_t>(e.a) * S() + static_cast<std::uint64_t>(e.s)], k);
      else if (e.a >= 0) add_entry(by_a[static_cast<std::size_t>(e.a)], k);
      else if (e.s >= 0) add_entry(by_s[static_cast<std::uint64_t>(e.s)], k);
      else add_entry(any, k);
    }
    std::vector<double> out(S() * A(), 0.0);
    const LastEntries none;
    for (std::size_t a = 0; a < A(); ++a)
      for (std::size_t s = 0; s < S(); ++s) {
        const auto ie = exact.find(static_cast<std::uint64_t>(a) * S() + s);
        const auto is = by_s.find(s);
        const LastEntries* groups[4] = {ie == exact.end() ? &none : &ie->second, &by_a[a],
                                        is == by_s.end() ? &none : &is->second, &any};
        std::uint32_t all = 0, partial = 0;
        for (const LastEntries* g : groups) {
          all = std::max(all, g->all);
          partial = std::max(partial, g->partial);
        }
        if (all == 0 && partial == 0) continue;
        if (all > partial) {  // the last entry covers every (s', o); T and Z rows sum to 1
          out[s * A() + a] = R_[all - 1].value;
          continue;
        }
        double r = 0;
        for (const auto& t : m.T[a].row(s)) {
          const auto n = static_cast<std::uint64_t>(t.col);
          double inner = 0;
          for (const auto& z : m.Z[a].row(static_cast<std::size_t>(t.col))) {
            const auto o = static_cast<std::uint64_t>(z.col);
            std::uint32_t best = 0;
            for (const LastEntries* g : groups) best = std::max(best, last_of(*g, n, o, n * O() + o));
            if (best != 0) inner += z.p * R_[best - 1].value;
          }
          r += t.p * inner;
        }
        out[s * A() + a] = r;
      }
    return out;
  }
};

void check_name(const std::string& what, const std::string& name) {
  double num;
  bool bad = name.empty() || name == "*" || parse_double(name, num);
  for (char c : name) bad = bad || std::isspace(static_cast<unsigned char>(c)) || c == ':' || c == '#';
  if (bad) throw std::invalid_argument("cannot write " + what + " name '" + name + "' to a .pomdp file");
}

// "states: 3" when the names are 0..n-1, else the names.
void names_line(std::ostream& out, const char* key, const std::vector<std::string>& names) {
  bool counted = true;
  for (std::size_t i = 0; i < names.size(); ++i) counted = counted && names[i] == std::to_string(i);
  out << key << ":";
  if (counted) {
    out << " " << names.size();
  } else {
    for (const auto& n : names) {
      check_name(key, n);
      out << " " << n;
    }
  }
  out << "\n";
}

void matrix_lines(std::ostream& out, const char* key, const std::vector<SparseRows>& m,
                  const Pomdp& p, const std::vector<std::string>& col_names) {
  const std::size_t cols = col_names.size();
  for (std::size_t a = 0; a < m.size(); ++a)
    for (std::size_t r = 0; r < m[a].rows(); ++r) {
      const auto row = m[a].row(r);
      if (row.size() * 2 > cols) {  // dense: one row line
        std::vector<double> dense(cols, 0.0);
        for (const auto& e : row) dense[static_cast<std::size_t>(e.col)] = e.p;
        out << key << ": " << p.action_names[a] << " : " << p.state_names[r] << "\n";
        for (std::size_t c = 0; c < cols; ++c) out << (c ? " " : "") << fmt(dense[c]);
        out << "\n";
      } else {
        for (const auto& e : row)
          out << key << ": " << p.action_names[a] << " : " << p.state_names[r] << " : "
              << col_names[static_cast<std::size_t>(e.col)] << " " << fmt(e.p) << "\n";
      }
    }
}

}  // namespace

Pomdp parse_pomdp(const std::string& text, const std::string& source_name, std::vector<std::string>* notes) {
  return Parser(text, source_name, notes).run();
}

Pomdp read_pomdp_file(const std::string& path, std::vector<std::string>* notes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_pomdp(ss.str(), path, notes);
}

std::string pomdp_to_text(const Pomdp& p) {
  p.validate();
  std::ostringstream out;
  out << "# POMDP in Cassandra's .pomdp format, written by efsim\n";
  out << "discount: " << fmt(p.discount) << "\n";
  out << "values: reward\n";
  names_line(out, "states", p.state_names);
  names_line(out, "actions", p.action_names);
  names_line(out, "observations", p.observation_names);
  if (!p.start.empty()) {
    out << "start:";
    for (double v : p.start) out << " " << fmt(v);
    out << "\n";
  }
  out << "\n";
  matrix_lines(out, "T", p.T, p, p.state_names);
  out << "\n";
  matrix_lines(out, "O", p.Z, p, p.observation_names);
  out << "\n";
  for (std::size_t a = 0; a < p.num_actions(); ++a)
    for (std::size_t s = 0; s < p.num_states(); ++s)
      if (p.reward(s, a) != 0)
        out << "R: " << p.action_names[a] << " : " << p.state_names[s] << " : * : * "
            << fmt(p.reward(s, a)) << "\n";
  return out.str();
}

void write_pomdp_file(const std::string& path, const Pomdp& pomdp) {
  write_file_atomic(path, pomdp_to_text(pomdp));
}

}  // namespace efsim::planner
