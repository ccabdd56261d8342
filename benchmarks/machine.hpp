#pragma once
// The machine a benchmark ran on (CPU model, CPUs, kernel, compiler, build, date), for the
// benchmark programs' tables and JSON files; the figures' captions are read from it.

#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>

#include <sys/utsname.h>
#include <unistd.h>

// The CMake build type (benchmarks/CMakeLists.txt defines it as $<CONFIG>).
#ifndef HAMILTON_BENCH_BUILD_TYPE
#define HAMILTON_BENCH_BUILD_TYPE ""
#endif

namespace hamilton_bench {

struct Machine {
  std::string cpu = "unknown";
  long cpus = 0;
  std::string kernel = "unknown";
  std::string compiler;
  std::string build;       // what the compiler was told: optimised or not, NDEBUG or not
  std::string build_type;  // CMake's CMAKE_BUILD_TYPE, "unknown" outside CMake
  std::string date_utc;    // when the run started, ISO 8601
};

inline Machine describe_machine() {
  Machine m;
  if (std::FILE* f = std::fopen("/proc/cpuinfo", "r")) {
    char line[512];
    while (std::fgets(line, sizeof line, f) != nullptr) {
      if (std::strncmp(line, "model name", 10) == 0) {
        const char* colon = std::strchr(line, ':');
        if (colon != nullptr) {
          std::string s = colon + 1;
          while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.erase(s.begin());
          while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
          m.cpu = s;
        }
        break;
      }
    }
    std::fclose(f);
  }
  m.cpus = sysconf(_SC_NPROCESSORS_ONLN);
  utsname u{};
  if (uname(&u) == 0) m.kernel = std::string(u.sysname) + " " + u.release;
#if defined(__clang__)
  m.compiler = std::string("clang++ ") + __clang_version__;
#elif defined(__GNUC__)
  m.compiler = std::string("g++ ") + __VERSION__;
#else
  m.compiler = "unknown compiler";
#endif
#if defined(__OPTIMIZE__) && defined(NDEBUG)
  m.build = "optimised, NDEBUG";
#elif defined(__OPTIMIZE__)
  m.build = "optimised, assertions on";
#else
  m.build = "NOT OPTIMISED (timings meaningless; build with -DCMAKE_BUILD_TYPE=Release)";
#endif
  m.build_type = std::strlen(HAMILTON_BENCH_BUILD_TYPE) > 0 ? HAMILTON_BENCH_BUILD_TYPE : "unknown";
  while (!m.compiler.empty() && m.compiler.back() == ' ') m.compiler.pop_back();
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  char date[32] = "unknown";
  if (gmtime_r(&now, &utc) != nullptr) std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
  m.date_utc = date;
  return m;
}

/// s as a JSON string literal, quotes included.
inline std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

/// The machine's fields as JSON members, without the braces (callers add their own).
inline std::string machine_json_members(const Machine& m) {
  return "\"cpu\": " + json_string(m.cpu) + ", \"cpus\": " + std::to_string(m.cpus) +
         ", \"kernel\": " + json_string(m.kernel) + ", \"compiler\": " + json_string(m.compiler) +
         ", \"build\": " + json_string(m.build) + ", \"build_type\": " + json_string(m.build_type) +
         ", \"date_utc\": " + json_string(m.date_utc);
}

}  // namespace hamilton_bench
