// tailor-link itself against the simulated board: the host program opens a pseudo-terminal
// as its serial port, and this test carries the bytes between the pty and the Verilated
// board's UART lines. The program uploads a frame, waits for the sensor stage and the
// swap, reads the frame back and checks it (--verify), and asks for the status.
#include <fcntl.h>
#include <pty.h>
#include <spawn.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "host/render_frame.hpp"
#include "host/scene.hpp"
#include "raster/csim.hpp"
#include "tests/board/board_sim.hpp"

extern char** environ;

namespace {

TEST(LinkPty, TailorLinkDrivesTheSimulatedBoard) {
  int host_side = -1, program_side = -1;
  char name[256] = {};
  if (openpty(&host_side, &program_side, name, nullptr, nullptr) != 0) {
    GTEST_SKIP() << "this machine gives no pseudo-terminals (no /dev/ptmx or devpts)";
  }
  termios t{};
  tcgetattr(program_side, &t);
  cfmakeraw(&t);
  tcsetattr(program_side, TCSANOW, &t);
  fcntl(host_side, F_SETFL, fcntl(host_side, F_GETFL) | O_NONBLOCK);

  const std::string log = testing::TempDir() + "tailor_link_pty.txt";
  std::vector<std::string> args{TAILOR_LINK, "--device", name, "--frames", "1", "--verify", "--timeout-ms", "120000"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);

  tailor::tests::board_sim b;
  std::size_t sent_back = 0;
  int status = 0;
  bool exited = false;
  for (std::uint64_t round = 0; round < 200000 && !exited; ++round) {
    std::uint8_t buf[4096];
    const auto n = ::read(host_side, buf, sizeof buf);
    if (n > 0) b.driver.send({buf, buf + n});
    for (int i = 0; i < 2000; ++i) b.cycle();
    if (b.receiver.bytes.size() > sent_back) {
      const auto w = ::write(host_side, b.receiver.bytes.data() + sent_back, b.receiver.bytes.size() - sent_back);
      if (w > 0) sent_back += static_cast<std::size_t>(w);
    }
    exited = waitpid(pid, &status, WNOHANG) == pid;
  }
  if (!exited) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
  }
  posix_spawn_file_actions_destroy(&actions);
  close(host_side);
  close(program_side);
  std::ifstream in(log);
  std::stringstream out;
  out << in.rdbuf();
  ASSERT_TRUE(exited) << "tailor-link did not finish; its output:\n" << out.str();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out.str();
  EXPECT_NE(out.str().find("frame 0: sent and shown, read back equal"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("board: 1 frames shown, 0 bad commands, 0 dropped pixels, 0 framing errors"), std::string::npos)
      << out.str();

  // And the display shows it.
  const auto scene = tailor::host::builtin_ir_flyby();
  const auto frame = tailor::raster::csim<tailor::raster::ir_config>::sensor(tailor::host::render_frame(scene, 0), scene.sensor_seed, 0);
  const auto [count, first] = tailor::tests::differences(b.next_frame().rgb, tailor::tests::scaled_up(frame));
  EXPECT_EQ(count, 0) << first;
  std::printf("tailor-link over a pty: %llu board cycles\n", static_cast<unsigned long long>(b.cycles));
}

}  // namespace
