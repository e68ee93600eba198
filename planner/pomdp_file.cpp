// .pomdp reader and writer. The reader tokenizes the whole file (':' is a
// token of its own, '#' starts a comment), keeps each token's line for error
// messages, fills dense T and O tables (so later entries simply overwrite
// earlier ones), keeps the R entries as given and reduces them at the end.
#include "planner/atomic_file.h"
#include "planner/pomdp_file.h"

#include <charconv>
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

struct REntry {
  int a, s, n, o;  // -1 = wildcard
  double value;
};

class Parser {
 public:
  Parser(const std::string& text, std::string name) : name_(std::move(name)), tok_(tokenize(text)) {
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
  std::vector<double> T_, O_;           // [(a*S + s)*S + s'], [(a*S + s')*O + o]
  std::vector<int> T_line_, O_line_;    // per (a,row): line of the last write, 0 = never
  std::vector<REntry> R_;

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
        fail(out.back().line, "unknown keyword '" + out.back().text + "'");
      }
      out.push_back(tok_[pos_++]);
    }
    return out;
  }

  double number(const Token& t) const {
    double v;
    if (!parse_double(t.text, v) || !std::isfinite(v)) fail(t.line, "bad number '" + t.text + "'");
    return v;
  }
  double probability(const Token& t) const {
    const double v = number(t);
    if (v < 0 || v > 1) fail(t.line, "probability " + t.text + " outside [0,1]");
    return v;
  }

  // A run of digits as a number; too large is an error at its line (std::stoul
  // would throw a bare "stoul").
  unsigned long count(const Token& t) const {
    unsigned long v = 0;
    const auto r = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
    if (r.ec != std::errc() || r.ptr != t.text.data() + t.text.size())
      fail(t.line, "number '" + t.text + "' is too large");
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
    fail(t.line, std::string("unknown ") + kKindName[k] + " '" + t.text + "'");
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
      fail(ops[1].line, std::string(kKindPlural[k]) + ": unexpected '" + ops[1].text + "' after the count");
    if (ops.size() == 1 && all_digits(ops[0].text)) {
      const unsigned long n = count(ops[0]);
      if (n == 0) fail(ops[0].line, std::string(kKindPlural[k]) + ": count must be > 0");
      for (unsigned long i = 0; i < n; ++i) names_[k].push_back(std::to_string(i));
    } else {
      for (const Token& t : ops) {
        double num;
        if (t.text == "*" || parse_double(t.text, num))
          fail(t.line, std::string(kKindPlural[k]) + ": want a count or names, got '" + t.text + "'");
        if (!lookup_[k].emplace(t.text, static_cast<int>(names_[k].size())).second)
          fail(t.line, std::string("duplicate ") + kKindName[k] + " '" + t.text + "'");
        names_[k].push_back(t.text);
      }
    }
    declared_[k] = true;
  }

  void need_preamble(int line) {
    if (preamble_done_) return;
    for (int k = 0; k < 3; ++k)
      if (!declared_[k])
        fail(line, std::string(kKindPlural[k]) + " must be declared before this line");
    if (!have_discount_) fail(line, "discount must be declared before this line");
    T_.assign(A() * S() * S(), 0.0);
    O_.assign(A() * S() * O(), 0.0);
    T_line_.assign(A() * S(), 0);
    O_line_.assign(A() * S(), 0);
    preamble_done_ = true;
  }

  void statement() {
    const Token kw = tok_[pos_];
    if (!statement_starts(pos_)) {
      if (is_keyword(kw.text)) fail(kw.line, "expected ':' after '" + kw.text + "'");
      fail(kw.line, "unexpected '" + kw.text + "' (want discount, values, states, actions, "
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
      if (discount_ < 0 || discount_ > 1) fail(ops[0].line, "discount " + ops[0].text + " outside [0,1]");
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
    if (std::abs(sum - 1) > 1e-9) fail(line, "start: sums to " + short_num(sum) + " (want 1)");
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

  // A dense block of `rows` x `cols` probabilities: numbers, `uniform`, or (square only) `identity`.
  std::vector<double> prob_block(const char* what, std::size_t rows, std::size_t cols, int line,
                                 bool allow_identity) {
    const auto ops = operands();
    std::vector<double> out(rows * cols, 0.0);
    if (ops.size() == 1 && ops[0].text == "uniform") {
      std::fill(out.begin(), out.end(), 1.0 / static_cast<double>(cols));
      return out;
    }
    if (ops.size() == 1 && ops[0].text == "identity") {
      if (!allow_identity || rows != cols) fail(ops[0].line, std::string(what) + ": 'identity' needs a square matrix");
      for (std::size_t i = 0; i < rows; ++i) out[i * cols + i] = 1;
      return out;
    }
    if (ops.size() != rows * cols)
      fail(ops.empty() ? line : ops.back().line,
           std::string(what) + ": want " + std::to_string(rows * cols) + " probabilities, got " +
               std::to_string(ops.size()));
    for (std::size_t i = 0; i < ops.size(); ++i) out[i] = probability(ops[i]);
    return out;
  }

  // T and O share their shape: table[(a*S + r)*cols + c].
  void matrix_entry(const char* what, Kind row_kind, Kind col_kind, std::vector<double>& table,
                    std::vector<int>& row_line, int line) {
    const std::size_t cols = names_[col_kind].size();
    const int a = element(kAction, next_token("action"));
    if (at_end() || peek().text != ":") {  // whole matrix
      const auto m = prob_block(what, S(), cols, line, true);
      for (int aa : range(a, A()))
        for (std::size_t r = 0; r < S(); ++r) {
          std::copy(m.begin() + static_cast<long>(r * cols), m.begin() + static_cast<long>((r + 1) * cols),
                    table.begin() + static_cast<long>((aa * S() + r) * cols));
          row_line[aa * S() + r] = line;
        }
      return;
    }
    ++pos_;
    const int r = element(row_kind, next_token(kKindName[row_kind]));
    if (at_end() || peek().text != ":") {  // one row
      const auto m = prob_block(what, 1, cols, line, false);
      for (int aa : range(a, A()))
        for (int rr : range(r, S())) {
          std::copy(m.begin(), m.end(), table.begin() + static_cast<long>((aa * S() + rr) * cols));
          row_line[aa * S() + rr] = line;
        }
      return;
    }
    ++pos_;
    const int c = element(col_kind, next_token(kKindName[col_kind]));
    const auto ops = operands();
    if (ops.size() != 1)
      fail(line, std::string(what) + ": want one probability after the entry, got " + std::to_string(ops.size()));
    const double p = probability(ops[0]);
    for (int aa : range(a, A()))
      for (int rr : range(r, S())) {
        for (int cc : range(c, cols)) table[(aa * S() + rr) * cols + cc] = p;
        row_line[aa * S() + rr] = line;
      }
  }

  void transition(int line) { matrix_entry("T", kState, kState, T_, T_line_, line); }
  void observation(int line) { matrix_entry("O", kState, kObs, O_, O_line_, line); }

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

  void check_rows(const char* what, const std::vector<double>& table, const std::vector<int>& row_line,
                  std::size_t cols, const char* row_kind) const {
    for (std::size_t a = 0; a < A(); ++a)
      for (std::size_t r = 0; r < S(); ++r) {
        double sum = 0;
        for (std::size_t c = 0; c < cols; ++c) sum += table[(a * S() + r) * cols + c];
        if (std::abs(sum - 1) <= 1e-9) continue;
        const int line = row_line[a * S() + r];
        const std::string where = std::string(what) + ": action " + std::to_string(a) + " (" +
                                  names_[kAction][a] + "), " + row_kind + " " + std::to_string(r) +
                                  " (" + names_[kState][r] + ")";
        if (line == 0) fail(eof_line_, where + ": row never given");
        fail(line, where + ": row sums to " + short_num(sum) + " (want 1)");
      }
  }

  Pomdp finish() {
    need_preamble(eof_line_);
    check_rows("T", T_, T_line_, S(), "state");
    check_rows("O", O_, O_line_, O(), "state");
    Pomdp m;
    m.state_names = names_[kState];
    m.action_names = names_[kAction];
    m.observation_names = names_[kObs];
    m.discount = discount_;
    m.start = start_;
    for (std::size_t a = 0; a < A(); ++a) {
      std::vector<std::vector<double>> t(S()), z(S());
      for (std::size_t s = 0; s < S(); ++s) {
        t[s].assign(T_.begin() + static_cast<long>((a * S() + s) * S()),
                    T_.begin() + static_cast<long>((a * S() + s + 1) * S()));
        z[s].assign(O_.begin() + static_cast<long>((a * S() + s) * O()),
                    O_.begin() + static_cast<long>((a * S() + s + 1) * O()));
      }
      m.T.push_back(SparseRows::from_dense(t));
      m.Z.push_back(SparseRows::from_dense(z));
    }
    m.R = expected_rewards(m);
    if (cost_)
      for (double& r : m.R) r = -r;
    try {
      m.validate();
    } catch (const std::exception& e) {
      fail(eof_line_, e.what());
    }
    return m;
  }

  // R(s,a) = Σ_{s'} T Σ_o Z R(s,a,s',o), where R(s,a,s',o) is the last entry
  // matching it (0 when none). Entries are bucketed per (a,s) in file order.
  std::vector<double> expected_rewards(const Pomdp& m) const {
    std::vector<std::vector<int>> bucket(A() * S());
    for (std::size_t i = 0; i < R_.size(); ++i)
      for (int a : range(R_[i].a, A()))
        for (int s : range(R_[i].s, S())) bucket[a * S() + s].push_back(static_cast<int>(i));
    std::vector<double> out(S() * A(), 0.0);
    std::vector<double> dense;
    for (std::size_t a = 0; a < A(); ++a)
      for (std::size_t s = 0; s < S(); ++s) {
        const auto& b = bucket[a * S() + s];
        if (b.empty()) continue;
        // The last entry covering every (s',o) makes all earlier ones irrelevant.
        std::size_t first = 0;
        for (std::size_t k = b.size(); k-- > 0;)
          if (R_[b[k]].n < 0 && R_[b[k]].o < 0) { first = k; break; }
        if (first + 1 == b.size() && R_[b[first]].n < 0 && R_[b[first]].o < 0) {
          out[s * A() + a] = R_[b[first]].value;  // T and Z rows sum to 1
          continue;
        }
        dense.assign(S() * O(), 0.0);
        for (std::size_t k = first; k < b.size(); ++k) {
          const REntry& e = R_[b[k]];
          for (int n : range(e.n, S()))
            for (int o : range(e.o, O())) dense[n * O() + o] = e.value;
        }
        double r = 0;
        for (const auto& t : m.T[a].row(s)) {
          double inner = 0;
          for (const auto& z : m.Z[a].row(static_cast<std::size_t>(t.col)))
            inner += z.p * dense[static_cast<std::size_t>(t.col) * O() + static_cast<std::size_t>(z.col)];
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

Pomdp parse_pomdp(const std::string& text, const std::string& source_name) {
  return Parser(text, source_name).run();
}

Pomdp read_pomdp_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_pomdp(ss.str(), path);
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
