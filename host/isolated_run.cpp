#include "isolated_run.h"

#include "exit_codes.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace capmesh::host {
namespace {

bool write_all(int fd, const std::string& bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += static_cast<size_t>(n);
    }
    return true;
}

RunOutcome failed(int code) {
    RunOutcome o;
    o.exit_code = code;
    return o;
}

}  // namespace

RunOutcome run_isolated(const std::function<RunOutcome()>& work, const std::string& where, double deadline_s) {
    int fds[2];
    if (pipe(fds) != 0) {
        std::cerr << where << "cannot create a pipe for --isolate: " << std::strerror(errno) << "\n";
        return failed(kExitPluginError);
    }
    // Whatever is buffered now would otherwise be printed twice.
    std::cout.flush();
    std::fflush(nullptr);
    const pid_t child = fork();
    if (child < 0) {
        std::cerr << where << "cannot fork for --isolate: " << std::strerror(errno) << "\n";
        close(fds[0]);
        close(fds[1]);
        return failed(kExitPluginError);
    }
    if (child == 0) {
        close(fds[0]);
        int code = 0;
        try {
            const RunOutcome outcome = work();
            code = write_all(fds[1], encode_outcome(outcome)) ? 0 : 1;
        } catch (...) {
            code = 1;
        }
        std::cout.flush();
        std::fflush(nullptr);
        _exit(code);  // no atexit handlers, no plugin deinit: those belong to the parent
    }
    close(fds[1]);
    std::string bytes;
    char buffer[1 << 16];
    const auto start = std::chrono::steady_clock::now();
    bool killed = false;
    for (;;) {
        int wait_ms = -1;
        if (deadline_s > 0) {
            const double left = deadline_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            if (left <= 0) {
                kill(child, SIGKILL);
                killed = true;
                break;
            }
            wait_ms = static_cast<int>(left * 1000) + 1;
        }
        pollfd p{fds[0], POLLIN, 0};
        const int ready = poll(&p, 1, wait_ms);
        if (ready < 0 && errno == EINTR) continue;  // Ctrl-C reaches the child too; it answers with its outcome
        if (ready == 0) continue;                    // the deadline check above decides
        const ssize_t n = read(fds[0], buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        bytes.append(buffer, static_cast<size_t>(n));
    }
    close(fds[0]);
    int status = 0;
    while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    if (isatty(STDERR_FILENO)) std::fputs("\r\033[K", stderr);  // a progress bar the child left
    if (killed) {
        std::cerr << where << "the isolated plugin process did not stop within " << deadline_s
                  << " s and was killed; nothing written\n";
        return failed(kExitMeshingFailed);
    }
    if (WIFSIGNALED(status)) {
        const int sig = WTERMSIG(status);
        std::cerr << where << "a plugin crashed in the isolated process (signal " << sig << ", " << strsignal(sig)
                  << "); nothing written\n";
        return failed(kExitPluginError);
    }
    auto outcome = decode_outcome(bytes);
    if (!outcome) {
        std::cerr << where << "the isolated plugin process ended (exit status "
                  << (WIFEXITED(status) ? WEXITSTATUS(status) : -1) << ") without a result; nothing written\n";
        return failed(kExitPluginError);
    }
    return std::move(*outcome);
}

}  // namespace capmesh::host
