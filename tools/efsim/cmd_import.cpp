// efsim import: a SUMO network (--net F.net.xml) or an OpenDRIVE map
// (--opendrive F.xodr, converted by SUMO's netconvert with the type map the
// project ships, worlds/opendrive.typ.xml) -> a world file.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "planner/atomic_file.h"
#include "tools/efsim/commands.h"
#include "worlds/sumo_import.h"
#include "worlds/world_file.h"

extern char** environ;

namespace efsim::cli {
namespace {

namespace fs = std::filesystem;

struct ImportArgs {
  std::string net, opendrive, out, type_map = "worlds/opendrive.typ.xml", net_out;
  worlds::ImportOptions opt;
};

// A shipped data file: as given, else where `cmake --install` put it.
std::string data_file(const std::string& rel) {
  std::error_code ec;
  if (fs::exists(rel, ec)) return rel;
  return shipped_world_file(fs::path(rel).filename().string());
}

std::string find_on_path(const std::string& exe) {
  const char* path = std::getenv("PATH");
  std::istringstream in(path ? path : "");
  std::string dir;
  while (std::getline(in, dir, ':')) {
    const fs::path p = fs::path(dir.empty() ? "." : dir) / exe;
    if (::access(p.c_str(), X_OK) == 0) return p.string();
  }
  return {};
}

// A scratch folder removed on every exit path.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "efsim-import-XXXXXX").string();
    if (!::mkdtemp(t.data())) throw std::runtime_error("cannot create a temporary folder in " + fs::temp_directory_path().string());
    path = t;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Runs netconvert (no shell), its output in `log`; throws with the last line on failure.
void run_netconvert(const std::string& exe, const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  std::vector<std::string> all{exe};
  all.insert(all.end(), args.begin(), args.end());
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  // netconvert reads its XML schemas from $SUMO_HOME; without it every input
  // is "invalid document structure". Debian's sumo puts them here.
  std::vector<std::string> env_s;
  bool have_home = false;
  for (char** e = environ; *e; ++e) {
    env_s.emplace_back(*e);
    have_home = have_home || env_s.back().rfind("SUMO_HOME=", 0) == 0;
  }
  if (!have_home) env_s.emplace_back("SUMO_HOME=/usr/share/sumo");
  std::vector<char*> envp;
  for (auto& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot run " + exe + ": " + std::strerror(rc));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream in(log);
    std::string line, last;
    while (std::getline(in, line))
      if (!line.empty()) last = line;
    throw std::runtime_error("netconvert failed (" +
                             (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status)) : std::string("killed")) +
                             "): " + last);
  }
}

void import_command(ImportArgs a) {
  if (a.net.empty() == a.opendrive.empty()) throw std::runtime_error("import: give exactly one of --net and --opendrive");
  a.opt.template_world = data_file(a.opt.template_world);
  std::string net = a.net;
  std::unique_ptr<TempDir> tmp;
  if (!a.opendrive.empty()) {
    std::error_code ec;
    if (!fs::is_regular_file(a.opendrive, ec)) throw std::runtime_error(a.opendrive + ":0: cannot open OpenDRIVE file");
    const std::string exe = find_on_path("netconvert");
    if (exe.empty())
      throw std::runtime_error(
          "import --opendrive needs SUMO's netconvert, not found on PATH: install the Debian package 'sumo' "
          "(apt-get install sumo sumo-tools)");
    const std::string typemap = data_file(a.type_map);
    if (!fs::is_regular_file(typemap, ec)) throw std::runtime_error(typemap + ":0: cannot open netconvert type map");
    tmp = std::make_unique<TempDir>();
    net = a.net_out.empty() ? (tmp->path / "map.net.xml").string() : a.net_out;
    const std::string poly = (tmp->path / "objects.poly.xml").string();
    run_netconvert(exe,
                   {"--opendrive-files", a.opendrive, "--type-files", typemap, "--output-file", net,
                    "--polygon-output", poly, "--no-turnarounds", "true", "--no-warnings", "true"},
                   tmp->path / "netconvert.log");
    if (fs::exists(poly, ec)) a.opt.polygon_files.push_back(poly);  // the map's OpenDRIVE objects
  }
  if (a.opt.name.empty()) a.opt.name = fs::path(a.net.empty() ? a.opendrive : a.net).stem().stem().string();
  const std::string text = worlds::import_sumo_net(net, a.opt);
  worlds::parse_world(text, a.out);  // what is written must load (throws FILE:LINE otherwise)
  planner::write_file_atomic(a.out, text);
  const auto sc = worlds::parse_world(text, a.out);
  std::printf("%s: %zu lanes, %zu rival routes, %zu occluders, ego route from the import's stop line\n",
              a.out.c_str(), sc.lanes.size(), sc.rival_routes.size(), sc.occluders.size());
}

}  // namespace

void register_import_commands(CLI::App& app) {
  auto args = std::make_shared<ImportArgs>();
  args->opt.template_world = "worlds/t_intersection.xml";
  auto* c = app.add_subcommand("import", "Write a world file from a SUMO network or an OpenDRIVE map");
  c->add_option("--net", args->net, "SUMO network F.net.xml");
  c->add_option("--opendrive", args->opendrive, "OpenDRIVE map F.xodr (needs SUMO's netconvert: Debian 'sumo')");
  c->add_option("--poly", args->opt.polygon_files, "SUMO polygon file(s) (polyconvert <poly>) -> occluders of visibility 'no'");
  c->add_option("--ego-from", args->opt.ego_from, "Edge or lane the ego comes from (default: a stop-controlled approach)");
  c->add_option("--ego-to", args->opt.ego_to, "Edge or lane the ego leaves on (default: turning left)");
  c->add_option("--minor-rule", args->opt.minor_rule, "Rule of SUMO minor links ('m'): stop or yield")
      ->check(CLI::IsMember({"stop", "yield"}))
      ->capture_default_str();
  c->add_option("--radius", args->opt.radius_m, "Keep lanes and routes within this distance (m) of the junction")
      ->check(positive_number())
      ->capture_default_str();
  c->add_option("--template", args->opt.template_world,
                "World whose environments, traffic, perception, ego, episode and modia settings are copied")
      ->capture_default_str();
  c->add_option("--type-map", args->type_map, "netconvert type map for --opendrive")->capture_default_str();
  c->add_option("--net-out", args->net_out, "Also keep the .net.xml netconvert wrote (--opendrive)");
  c->add_option("--name", args->opt.name, "World name (default: the input file's stem)");
  c->add_option("--out", args->out, "World file to write")->required();
  c->callback([args] { import_command(*args); });
}

}  // namespace efsim::cli
