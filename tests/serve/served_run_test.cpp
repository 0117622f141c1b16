// `dtec serve` and `dtec headsets` as processes: a served run equals the
// in-process run byte for byte, survives SIGKILLs of the server, drains on
// SIGTERM, and the emulator exits 2 on a refusal it cannot get past.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>
#include <string>
#include <thread>

#include "../support/run_command.hpp"
#include "../support/temp_dir.hpp"

namespace dtec {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using test::quoted;

constexpr char kToken[] = "0123456789abcdef0123";

/// A free loopback port (bound to 0, then released: a restarted server
/// takes the same one again).
int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  ::close(fd);
  return ntohs(a.sin_port);
}

pid_t spawn(const std::string& command, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", ("exec " + command + " >>" + quoted(log.string()) + " 2>&1").c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

/// Waits for `pid` at most `limit`; its exit code, or -1 (then it is killed).
int wait_exit(pid_t pid, std::chrono::milliseconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  int status = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    std::this_thread::sleep_for(5ms);
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

class ServedRun : public ::testing::Test {
protected:
  void SetUp() override {
    std::ofstream(dir_.path() / "tokens") << "# tenant token\nalice " << kToken
                                          << "\nbob bbbbbbbbbbbbbbbbbbbbbbbb\n";
    std::ofstream(dir_.path() / "token") << kToken << "\n";
    std::ofstream(dir_.path() / "bad-token") << "not-a-token-of-anyone\n";
  }

  std::string config() const { return test::source_file("configs/paper.toml"); }

  /// `dtec serve` on `port` with `extra` flags, its log in serve.log.
  pid_t serve(int port, const std::string& algorithm, const std::string& extra = "") {
    const std::string cmd = test::dtec_binary() + " serve --config " + config() +
                            " --algorithm " + algorithm + " --listen 127.0.0.1:" +
                            std::to_string(port) + " --state " +
                            quoted((dir_.path() / "state").string()) + " --tokens " +
                            quoted((dir_.path() / "tokens").string()) + " --seed 3 " + extra;
    const pid_t pid = spawn(cmd, dir_.path() / "serve.log");
    wait_listening(port, pid);
    return pid;
  }

  /// Until a TCP connect to the port succeeds (at most 20 s), or fails at
  /// once, with the server's log, if the server exited instead.
  void wait_listening(int port, pid_t pid) const {
    const auto until = std::chrono::steady_clock::now() + 20s;
    while (std::chrono::steady_clock::now() < until) {
      const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
      sockaddr_in a{};
      a.sin_family = AF_INET;
      a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      a.sin_port = htons(static_cast<std::uint16_t>(port));
      const bool up = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
      ::close(fd);
      if (up) return;
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        FAIL() << "the server exited (status " << status << ") before listening on port " << port
               << ":\n"
               << log_tail();
      }
      std::this_thread::sleep_for(10ms);
    }
    FAIL() << "no server on port " << port << " after 20 s:\n" << log_tail();
  }

  /// The server log's last lines, for a failure's message.
  std::string log_tail() const {
    const std::string all = log();
    return all.size() > 3000 ? all.substr(all.size() - 3000) : all;
  }

  std::string headsets(int port, const std::string& out, int rounds,
                       const std::string& extra = "", const char* token = "token",
                       int seed = 3) const {
    return "timeout 180 " + test::dtec_binary() + " headsets --connect 127.0.0.1:" + std::to_string(port) +
           " --token-file " + quoted((dir_.path() / token).string()) + " --config " + config() +
           " --rounds " + std::to_string(rounds) + " --seed " + std::to_string(seed) +
           " --out " + quoted((dir_.path() / out).string()) + " " + extra;
  }

  std::string in_process(const std::string& algorithm, const std::string& out, int rounds,
                         const std::string& extra = "", int seed = 3) const {
    return "timeout 180 " + test::dtec_binary() + " -q run --config " + config() + " --algorithm " + algorithm +
           " --rounds " + std::to_string(rounds) + " --seed " + std::to_string(seed) +
           " --out " + quoted((dir_.path() / out).string()) + " " + extra;
  }

  void expect_same_outputs(const std::string& a, const std::string& b) const {
    for (const char* f : {"metrics.csv", "users.csv"}) {
      const std::string x = test::slurp(dir_.path() / a / f), y = test::slurp(dir_.path() / b / f);
      EXPECT_FALSE(x.empty()) << a << "/" << f;
      EXPECT_EQ(x, y) << f << " of the served run differs from the in-process run's";
    }
  }

  std::string log() const { return test::slurp(dir_.path() / "serve.log"); }

  /// Until the session's first checkpoint exists (at most 60 s): from then
  /// on a restarted server has it to resume.
  void wait_first_checkpoint() const {
    const auto until = std::chrono::steady_clock::now() + 60s;
    const fs::path dir = dir_.path() / "state" / "sessions";
    while (std::chrono::steady_clock::now() < until) {
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(dir, ec)) {
        if (e.path().extension() == ".ckpt") return;
      }
      std::this_thread::sleep_for(10ms);
    }
    FAIL() << "no session checkpoint in " << dir;
  }

  test::TempDir dir_{"dtec-served"};
};

TEST_F(ServedRun, DtOptEqualsTheInProcessRunByteForByte) {
  const int port = free_port();
  const pid_t server = serve(port, "dt-opt");
  const auto r = test::run_command(headsets(port, "served", 3));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(test::run_command(in_process("dt-opt", "local", 3)).exit_code, 0);
  expect_same_outputs("served", "local");
  ::kill(server, SIGTERM);
  EXPECT_EQ(wait_exit(server, 30s), 0) << log();
  EXPECT_NE(log().find("event=stopped"), std::string::npos) << log();
}

/// The headsets send the gaze samples their traces were tiled from and the
/// server tiles them: the same run again. A round's gaze at K = 4, ΔT = 100
/// is about 207 KiB, over the default message limit.
TEST_F(ServedRun, GazeAttentionEqualsTheInProcessRunByteForByte) {
  const int port = free_port();
  const std::string limit = "--max-message-bytes 262144";
  const pid_t server = serve(port, "dt-opt", limit);
  const auto r = test::run_command(headsets(port, "served", 3, "--attention gaze"));
  ASSERT_EQ(r.exit_code, 0) << r.output << log();
  ASSERT_EQ(test::run_command(in_process("dt-opt", "local", 3)).exit_code, 0);
  expect_same_outputs("served", "local");
  ::kill(server, SIGTERM);
  EXPECT_EQ(wait_exit(server, 30s), 0) << log();
}

TEST_F(ServedRun, LaggedGazeAttentionEqualsTheInProcessRunByteForByte) {
  // Each entry the samples of an earlier slot, as the twin's lagged reports.
  const int port = free_port();
  const std::string lag = "--set twin.attention_prediction=lag --set twin.attention_lag_slots=7";
  const pid_t server = serve(port, "dt-opt", "--max-message-bytes 262144 " + lag);
  const auto r = test::run_command(headsets(port, "served-lag", 2, "--attention gaze " + lag));
  ASSERT_EQ(r.exit_code, 0) << r.output << log();
  ASSERT_EQ(test::run_command(in_process("dt-opt", "local-lag", 2, lag)).exit_code, 0);
  expect_same_outputs("served-lag", "local-lag");
  ::kill(server, SIGTERM);
  EXPECT_EQ(wait_exit(server, 30s), 0) << log();
}

TEST_F(ServedRun, GazeAttentionThatCannotBeServedExitsTwo) {
  // A trace cache holds counts only; refused before connecting (no server).
  auto r = test::run_command(headsets(free_port(), "a", 1,
                                      "--attention gaze --set gaze.source=cache "
                                      "--set gaze.cache_file=trace.bin"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--attention gaze"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not gaze samples"), std::string::npos) << r.output;
  r = test::run_command(headsets(free_port(), "b", 1, "--attention yaw"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--attention"), std::string::npos) << r.output;
  // A round of gaze over the server's default limit: refused, not retried.
  const int port = free_port();
  const pid_t server = serve(port, "dt-opt");
  r = test::run_command(headsets(port, "c", 1, "--attention gaze"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("RESOURCE_EXHAUSTED"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--max-message-bytes"), std::string::npos) << r.output;
  ::kill(server, SIGTERM);
  EXPECT_EQ(wait_exit(server, 30s), 0);
}

TEST_F(ServedRun, SynchronousLearnerEqualsTheInProcessRun) {
  const int port = free_port();
  // A deadline its training fits in: no decision is replaced by the fallback.
  const pid_t server = serve(port, "fper-cddpg", "--learning sync --decision-deadline 600");
  const auto r = test::run_command(headsets(port, "served", 3));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(test::run_command(in_process("fper-cddpg", "local", 3)).exit_code, 0);
  expect_same_outputs("served", "local");
  ::kill(server, SIGTERM);
  EXPECT_EQ(wait_exit(server, 30s), 0) << log();
}

/// The column `name` of metrics.csv's data rows.
std::vector<double> metrics_column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line, cell;
  std::getline(in, line);
  std::istringstream header(line);
  int index = -1;
  for (int i = 0; std::getline(header, cell, ','); ++i) {
    if (cell == name) index = i;
  }
  std::vector<double> values;
  if (index < 0) return values;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    for (int i = 0; std::getline(row, cell, ','); ++i) {
      if (i == index) values.push_back(std::stod(cell));
    }
  }
  return values;
}

TEST_F(ServedRun, AsynchronousLearnerTrainsOnItsOwnThread) {
  const int port = free_port();
  // Updates from the first round's 50th slot on; the default deadline. At
  // the real pace of a 1000 Hz frame rate (4.8 s), so that the training
  // thread, at the lowest priority, gets a share of a core that the other
  // tests keep busy: as fast as possible, the run can end before it ran.
  const std::string sets =
      " --set agent.tuned.learning_starts=50 --set system.frame_rate_hz=1000";
  const pid_t server = serve(port, "fper-cddpg", sets);
  const auto r = test::run_command(headsets(port, "served", 3, sets + " --realtime"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string metrics = test::slurp(dir_.path() / "served" / "metrics.csv");
  const std::vector<double> updates = metrics_column(metrics, "updates");
  ASSERT_EQ(updates.size(), 3U) << metrics;
  // The training thread ran updates and the rounds' statistics reached the
  // client; a decision never waited for them (no fallback).
  EXPECT_GT(updates[1] + updates[2], 0) << metrics;
  for (const double loss : metrics_column(metrics, "critic_loss")) EXPECT_TRUE(std::isfinite(loss));
  EXPECT_EQ(log().find("event=fallback"), std::string::npos) << log();
  ::kill(server, SIGTERM);
  EXPECT_EQ(wait_exit(server, 30s), 0) << log();
}

/// SIGKILLs at random instants while the emulator runs at a real (fast)
/// slot rate; every restart resumes the session, and the run's outputs are
/// those of an uninterrupted in-process run.
TEST_F(ServedRun, DtOptSurvivesTwentySigkillsOfTheServer) {
  const int port = free_port();
  const std::string rate = "--set system.frame_rate_hz=4000";
  // A checkpoint after every decision: many kills land inside a write.
  pid_t server = serve(port, "dt-opt", rate + " --checkpoint-interval 0");
  // Three cells, each its own session, world and seed.
  const int seeds[] = {3, 4, 5};
  std::vector<pid_t> clients;
  for (const int seed : seeds) {
    clients.push_back(spawn(headsets(port, "served-" + std::to_string(seed), 20,
                                     rate + " --realtime --retry-for 60", "token", seed),
                            dir_.path() / ("headsets-" + std::to_string(seed) + ".log")));
  }
  wait_first_checkpoint();
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pause_ms(60, 220);
  int kills = 0;
  for (; kills < 20; ++kills) {
    std::this_thread::sleep_for(std::chrono::milliseconds(pause_ms(rng)));
    if (::waitpid(clients[0], nullptr, WNOHANG) == clients[0]) break;  // finished early
    ::kill(server, SIGKILL);
    ::waitpid(server, nullptr, 0);
    server = serve(port, "dt-opt", rate + " --checkpoint-interval 0");
  }
  EXPECT_EQ(kills, 20) << "the run ended before 20 kills; slow the slot rate";
  for (std::size_t i = 0; i < clients.size(); ++i) {
    const std::string seed = std::to_string(seeds[i]);
    EXPECT_EQ(wait_exit(clients[i], 120s), 0)
        << test::slurp(dir_.path() / ("headsets-" + seed + ".log"));
  }
  ::kill(server, SIGTERM);
  EXPECT_EQ(wait_exit(server, 30s), 0);
  for (const int seed : seeds) {
    const std::string s = std::to_string(seed);
    ASSERT_EQ(test::run_command(in_process("dt-opt", "local-" + s, 20, rate, seed)).exit_code, 0);
    expect_same_outputs("served-" + s, "local-" + s);
  }
  const std::string l = log();
  // Every restart found the sessions and loaded them.
  std::size_t restored = 0;
  for (auto at = l.find("event=session_restored"); at != std::string::npos;
       at = l.find("event=session_restored", at + 1)) {
    ++restored;
  }
  EXPECT_GE(restored, 20u) << l;
  EXPECT_EQ(l.find("internal error"), std::string::npos) << l;
}

TEST_F(ServedRun, LearnerResumesItsLastRoundAfterSigkills) {
  const int port = free_port();
  const std::string rate = "--set system.frame_rate_hz=8000";
  const std::string flags = rate + " --learning sync --decision-deadline 600";
  pid_t server = serve(port, "fper-cddpg", flags);
  const pid_t client = spawn(headsets(port, "served", 6, rate + " --realtime --retry-for 60"),
                             dir_.path() / "headsets.log");
  wait_first_checkpoint();
  for (int i = 0; i < 4; ++i) {
    std::this_thread::sleep_for(250ms);
    ::kill(server, SIGKILL);
    ::waitpid(server, nullptr, 0);
    server = serve(port, "fper-cddpg", flags);
  }
  EXPECT_EQ(wait_exit(client, 120s), 0) << test::slurp(dir_.path() / "headsets.log");
  ::kill(server, SIGTERM);
  EXPECT_EQ(wait_exit(server, 30s), 0);
  ASSERT_EQ(test::run_command(in_process("fper-cddpg", "local", 6, rate)).exit_code, 0);
  expect_same_outputs("served", "local");
  // The learned state each restart read is the last checkpoint written whole
  // before the kill, or the one whose write the kill fell into after its
  // rename (logged as begun, not yet as written): at most one checkpoint
  // interval, a round, of learning is lost. A restarted server, given the
  // same reports again, writes the same states again, but may skip one the
  // killed server began: a round's checkpoint still queued when the next
  // round's is submitted is replaced by it.
  std::string durable, in_flight;
  int reads = 0;
  std::istringstream lines(log());
  for (std::string line; std::getline(lines, line);) {
    const auto at = line.find("state_hash=");
    if (at == std::string::npos) continue;
    const std::string hash = line.substr(at + 11, 16);
    if (line.find("event=checkpoint_read") != std::string::npos) {
      ++reads;
      ASSERT_FALSE(durable.empty()) << line;
      EXPECT_TRUE(hash == durable || hash == in_flight)
          << "read " << hash << ", last written " << durable << ", begun " << in_flight << "\n"
          << log();
      durable = hash;
      in_flight.clear();
    } else if (line.find("event=checkpoint_written") != std::string::npos) {
      EXPECT_EQ(hash, in_flight) << line;  // the one begun
      durable = hash;
      in_flight.clear();
    } else if (line.find("event=checkpoint ") != std::string::npos) {
      in_flight = hash;
    }
  }
  EXPECT_EQ(reads, 4) << log();
  // No decision missed the deadline, the restored ones included.
  EXPECT_EQ(log().find("event=fallback"), std::string::npos) << log();
}

TEST_F(ServedRun, HeadsetsExitTwoNamingTheStatusOfARefusal) {
  const int port = free_port();
  const pid_t server = serve(port, "dt-opt");
  auto r = test::run_command(headsets(port, "a", 1, "", "bad-token"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("UNAUTHENTICATED"), std::string::npos) << r.output;
  r = test::run_command(headsets(port, "b", 1, "--set system.users=3"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("FAILED_PRECONDITION"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("config_hash"), std::string::npos) << r.output;
  ::kill(server, SIGTERM);
  EXPECT_EQ(wait_exit(server, 30s), 0);
}

TEST_F(ServedRun, ServeRefusesBadOptionsWithExitTwo) {
  // A server that starts instead of refusing is stopped by the timeout (exit 124).
  const std::string base = "timeout 60 " + test::dtec_binary() + " serve --config " + config() +
                           " --state " + quoted((dir_.path() / "s").string()) + " --tokens " +
                           quoted((dir_.path() / "tokens").string());
  auto r = test::run_command(base + " --algorithm dt-opt --listen 0.0.0.0:0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("TLS is required"), std::string::npos) << r.output;
  r = test::run_command(base + " --algorithm oracle --listen 127.0.0.1:0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not deployable"), std::string::npos) << r.output;
  r = test::run_command(base + " --algorithm ddpg --listen 127.0.0.1:0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("offline"), std::string::npos) << r.output;
  std::ofstream(dir_.path() / "short-tokens") << "alice short\n";
  r = test::run_command("timeout 60 " + test::dtec_binary() + " serve --config " + config() +
                        " --state " + quoted((dir_.path() / "s").string()) +
                        " --algorithm dt-opt --listen 127.0.0.1:0 --tokens " +
                        quoted((dir_.path() / "short-tokens").string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("short-tokens:1"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace dtec
