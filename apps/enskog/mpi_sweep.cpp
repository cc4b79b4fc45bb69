#include "mpi_sweep.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "enskog/core/error.hpp"

#ifdef ENSKOG_HAVE_MPI
#include <mpi.h>
#endif

namespace enskog::cli {

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

#ifndef ENSKOG_HAVE_MPI

int run_mpi_sweep(const SweepSpec& /*spec*/, SweepOptions /*options*/) {
  throw Error(
      "this enskog was built without MPI (-DENSKOG_MPI=OFF): run the sweep without mpirun, or split it "
      "with --shard i/n");
}

#else

namespace {

using Status = PointOutcome::Status;

// MPI_Init for the lifetime of the object.
class MpiSession {
 public:
  MpiSession() { MPI_Init(nullptr, nullptr); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  ~MpiSession() { MPI_Finalize(); }
};

int world_rank() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int world_size() {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

// Ranks on this node, which share its cores.
int ranks_on_this_node() {
  MPI_Comm node = MPI_COMM_NULL;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int size = 1;
  MPI_Comm_size(node, &size);
  MPI_Comm_free(&node);
  return size;
}

// Rank 0 does `work`; every rank learns whether it threw (its message is printed there).
bool on_rank_zero(int rank, const auto& work) {
  int ok = 1;
  if (rank == 0) {
    try {
      work();
    } catch (const std::exception& e) {
      fmt::print(stderr, "enskog: error: {}\n", e.what());
      ok = 0;
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return ok == 1;
}

const char* status_name(Status s) {
  switch (s) {
    case Status::skipped:
      return "skipped";
    case Status::finished:
      return "finished";
    case Status::failed:
      return "failed";
    case Status::pending:
      break;
  }
  return "pending";
}

Status status_of(const std::string& name) {
  if (name == "skipped") return Status::skipped;
  if (name == "finished") return Status::finished;
  if (name == "failed") return Status::failed;
  return Status::pending;
}

// This rank's outcomes of its own points, as JSON text for the gather.
std::string own_outcomes(const SweepResult& result, const Shard& shard) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < result.points.size(); ++i) {
    const auto& o = result.points[i];
    if (!shard.owns(i) || o.status == Status::pending) continue;
    list.push_back({{"index", i}, {"status", status_name(o.status)}, {"error", o.error}, {"summary", o.summary}});
  }
  return list.dump();
}

// Every rank's text on rank 0 (empty elsewhere).
std::vector<std::string> gather_texts(const std::string& mine, int rank, int size) {
  const int length = static_cast<int>(mine.size());
  std::vector<int> lengths(static_cast<std::size_t>(size));
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> offsets(static_cast<std::size_t>(size), 0);
  for (std::size_t r = 1; r < offsets.size(); ++r) offsets[r] = offsets[r - 1] + lengths[r - 1];
  std::string all(rank == 0 ? static_cast<std::size_t>(offsets.back() + lengths.back()) : 0U, '\0');
  MPI_Gatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  std::vector<std::string> texts;
  if (rank == 0) {
    for (std::size_t r = 0; r < lengths.size(); ++r) texts.push_back(all.substr(offsets[r], lengths[r]));
  }
  return texts;
}

}  // namespace

int run_mpi_sweep(const SweepSpec& spec, SweepOptions options) {
  const MpiSession mpi;
  const int rank = world_rank();
  const int size = world_size();
  options.shard = Shard{rank, size};
  if (options.cores <= 0) {
    options.cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / ranks_on_this_node());
  }
  if (rank != 0) options.progress = false;  // one redrawn line, not R of them
  if (!on_rank_zero(rank, [&] { prepare_sweep(spec, options.out_dir, options.force); })) return 2;
  MPI_Barrier(MPI_COMM_WORLD);

  SweepResult result;
  try {
    result = run_sweep(spec, options);
  } catch (const std::exception& e) {
    // The other ranks would wait for this one for ever.
    fmt::print(stderr, "enskog: error (rank {} of {}): {}\n", rank, size, e.what());
    MPI_Abort(MPI_COMM_WORLD, 2);
  }

  const std::vector<std::string> texts = gather_texts(own_outcomes(result, options.shard), rank, size);
  int counts[3] = {0, 0, 0};  // run now, finished before, failed
  const bool written = on_rank_zero(rank, [&] {
    for (std::size_t r = 0; r < texts.size(); ++r) {
      for (const auto& entry : nlohmann::json::parse(texts[r])) {
        auto& o = result.points.at(entry["index"].get<std::size_t>());
        o.status = status_of(entry["status"].get<std::string>());
        o.error = entry["error"].get<std::string>();
        o.summary = entry["summary"];
        counts[0] += o.status == Status::finished ? 1 : 0;
        counts[1] += o.status == Status::skipped ? 1 : 0;
        counts[2] += o.status == Status::failed ? 1 : 0;
      }
    }
    write_results(spec, options.out_dir, result.points);
    fmt::print("sweep {}: {} points over {} MPI ranks: {} run now, {} finished before, {} failed; results in {}\n",
               spec.name, spec.points.size(), size, counts[0], counts[1], counts[2],
               (options.out_dir / "results.csv").string());
  });
  MPI_Bcast(counts, 3, MPI_INT, 0, MPI_COMM_WORLD);
  if (!written) return 2;
  return counts[2] > 0 ? 1 : 0;
}

#endif

}  // namespace enskog::cli
