// Prints tools/study's statistics of a CSV file as JSON, for the reference test that compares
// them with statsmodels and scipy. Usage:
//   study_stats_probe anova FILE   rows: one participant's value in each condition
//   study_stats_probe corr FILE    rows: x,y
//   study_stats_probe mixed FILE   rows: group,y,x1[,x2...]
//   study_stats_probe holm FILE    rows: one p value
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "host_sim/study/stats.hpp"

namespace {

using teleop::study::Table;

Table read_rows(const char* path) {
  Table rows;
  std::FILE* f = std::fopen(path, "r");
  if (f == nullptr) {
    return rows;
  }
  char line[4096];
  while (std::fgets(line, sizeof line, f) != nullptr) {
    std::vector<double> row;
    char* p = line;
    while (*p != '\0' && *p != '\n') {
      char* end = nullptr;
      row.push_back(std::strtod(p, &end));
      if (end == p) {
        break;
      }
      p = (*end == ',') ? end + 1 : end;
    }
    if (!row.empty()) {
      rows.push_back(row);
    }
  }
  std::fclose(f);
  return rows;
}

void number(const char* key, double v, bool last = false) {
  std::printf("\"%s\": %.17g%s", key, v, last ? "" : ", ");
}

void list(const char* key, const std::vector<double>& v, bool last = false) {
  std::printf("\"%s\": [", key);
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::printf("%.17g%s", v[i], i + 1 < v.size() ? ", " : "");
  }
  std::printf("]%s", last ? "" : ", ");
}

int error(const std::string& e) {
  std::printf("{\"error\": \"%s\"}\n", e.c_str());
  return 1;
}

int anova(const Table& y) {
  const auto a = teleop::study::anova_rm(y);
  if (!a.ok()) {
    return error(a.error);
  }
  const auto pw = teleop::study::pairwise_holm(y);
  if (!pw.ok()) {
    return error(pw.error);
  }
  std::printf("{");
  number("f", a.f);
  number("df1", a.df_condition);
  number("df2", a.df_error);
  number("p", a.p);
  number("partial_eta2", a.partial_eta2);
  number("gg_epsilon", a.gg_epsilon);
  number("p_gg", a.p_gg);
  std::printf("\"pairs\": [");
  for (std::size_t i = 0; i < pw.pairs.size(); ++i) {
    const auto& q = pw.pairs[i];
    std::printf("{\"a\": %zu, \"b\": %zu, ", q.a, q.b);
    number("t", q.test.t);
    number("df", q.test.df);
    number("p", q.test.p);
    number("p_holm", q.p_holm, true);
    std::printf("}%s", i + 1 < pw.pairs.size() ? ", " : "");
  }
  std::printf("]}\n");
  return 0;
}

int corr(const Table& rows) {
  std::vector<double> x;
  std::vector<double> y;
  for (const auto& r : rows) {
    x.push_back(r.at(0));
    y.push_back(r.at(1));
  }
  const auto c = teleop::study::pearson(x, y);
  if (!c.ok()) {
    return error(c.error);
  }
  std::printf("{");
  number("r", c.r);
  number("p", c.p);
  number("slope", c.slope);
  number("intercept", c.intercept);
  number("slope_se", c.slope_se);
  number("intercept_se", c.intercept_se, true);
  std::printf("}\n");
  return 0;
}

int mixed(const Table& rows) {
  std::vector<double> y;
  std::vector<int> g;
  std::vector<std::vector<double>> x(rows.empty() ? 0 : rows.front().size() - 2);
  for (const auto& r : rows) {
    g.push_back(static_cast<int>(r.at(0)));
    y.push_back(r.at(1));
    for (std::size_t c = 0; c < x.size(); ++c) {
      x[c].push_back(r.at(c + 2));
    }
  }
  const auto m = teleop::study::mixed_random_intercept(y, x, g);
  if (!m.ok()) {
    return error(m.error);
  }
  std::printf("{");
  list("beta", m.beta);
  list("se", m.se);
  list("p", m.p);
  number("scale", m.scale);
  number("group_var", m.group_var);
  number("llf", m.reml_log_likelihood, true);
  std::printf("}\n");
  return 0;
}

int holm(const Table& rows) {
  std::vector<double> p;
  for (const auto& r : rows) {
    p.push_back(r.at(0));
  }
  const auto adj = teleop::study::holm(p);
  if (adj.size() != p.size()) {
    return error("bad p values");
  }
  std::printf("{");
  list("p_holm", adj, true);
  std::printf("}\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: study_stats_probe anova|corr|mixed|holm FILE\n");
    return 2;
  }
  const std::string kind = argv[1];
  const Table rows = read_rows(argv[2]);
  if (kind == "anova") {
    return anova(rows);
  }
  if (kind == "corr") {
    return corr(rows);
  }
  if (kind == "mixed") {
    return mixed(rows);
  }
  if (kind == "holm") {
    return holm(rows);
  }
  std::fprintf(stderr, "unknown kind %s\n", kind.c_str());
  return 2;
}
