// In-process read loop over whole trajectory files (Google Benchmark), reporting bytes of
// file read per second. Usage: bench_read FILE... [benchmark flags]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "kin/formats/format.hpp"

namespace {

void read_file(benchmark::State& state, const std::string& path) {
  const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
  std::int64_t particles = 0;
  for (auto _ : state) {
    auto reader = kin::formats::open_reader(path);
    kin::Frame frame;
    while (reader->next(frame)) particles += static_cast<std::int64_t>(frame.size());
    benchmark::DoNotOptimize(particles);
  }
  state.SetBytesProcessed(state.iterations() * bytes);
  state.counters["particles/s"] = benchmark::Counter(static_cast<double>(particles), benchmark::Counter::kIsRate);
}

void skip_file(benchmark::State& state, const std::string& path) {
  const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
  for (auto _ : state) {
    auto reader = kin::formats::open_reader(path);
    int frames = 0;
    while (reader->skip()) ++frames;
    benchmark::DoNotOptimize(frames);
  }
  state.SetBytesProcessed(state.iterations() * bytes);
}

// Lays out every frame of the file as text in memory (Writer::encode, the writers' own path
// without the file), reporting bytes of text made per second.
void encode_file(benchmark::State& state, const std::string& path, kin::formats::Format format) {
  std::vector<kin::Frame> frames;
  {
    auto reader = kin::formats::open_reader(path);
    kin::Frame frame;
    while (reader->next(frame)) frames.push_back(frame);
  }
  const std::string sink = "/dev/null";
  auto writer = kin::formats::open_writer(sink, format);
  std::string text;
  std::int64_t bytes = 0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < frames.size(); ++k) {
      writer->encode(frames[k], static_cast<std::int64_t>(k), text);
      bytes += static_cast<std::int64_t>(text.size());
    }
    benchmark::DoNotOptimize(text.data());
  }
  state.SetBytesProcessed(bytes);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--", 0) == 0) {
      args.push_back(argv[i]);
      continue;
    }
    const std::string name = std::filesystem::path(a).filename().string();
    benchmark::RegisterBenchmark(("read/" + name).c_str(), read_file, a)->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark(("skip/" + name).c_str(), skip_file, a)->Unit(benchmark::kMillisecond)->UseRealTime();
    for (const auto& [to, format] :
         {std::pair{"extxyz", kin::formats::Format::ExtXyz}, std::pair{"dump", kin::formats::Format::LammpsDump}}) {
      benchmark::RegisterBenchmark(("encode-" + std::string(to) + "/" + name).c_str(), encode_file, a, format)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
