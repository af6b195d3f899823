#include "ttql/pipeline/certify_pair.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

#include "ttql/core/memory.hpp"
#include "ttql/core/parallel.hpp"
#include "ttql/coq/coq_pair.hpp"
#include "ttql/documents/pair_documents.hpp"
#include "ttql/pipeline/reference_checks.hpp"
#include "ttql/results/delta.hpp"
#include "ttql/results/prop1_chain.hpp"
#include "ttql/results/prop1_instances.hpp"
#include "ttql/results/prop1_step.hpp"
#include "ttql/results/qstar_instances.hpp"
#include "ttql/solve/exact_cost.hpp"

namespace ttql {
namespace {

// Certifies Q* of each distinct MDP of the cube, spread over the cores.
void certify_cube(CornerCube& cube, const CertifyOptions& options, std::ostream* progress) {
  using clock = std::chrono::steady_clock;
  std::vector<double> ms(cube.distinct.size());
  // The retry of certify_pair: exact witnesses for the MDPs the checker solves, the rest as before.
  auto exact_here = [&](const Mdp& m) { return options.exact_where_checker_solves && checker_solves_exactly(m); };
  auto mode_of = [&](const Mdp& m) { return exact_here(m) ? SolveMode::exact : options.mode; };
  for (const CubeMdp& s : cube.distinct)  // refused before any corner's work
    if (mode_of(s.mdp) == SolveMode::exact) check_exact_feasible(s.mdp);
  parallel_for(cube.distinct.size(), default_workers(), [&](std::size_t j) {
    const auto t0 = clock::now();
    const Mdp& m = cube.distinct[j].mdp;
    cube.distinct[j].cert =
        certify_qstar(m, mode_of(m), exact_here(m) ? std::numeric_limits<std::size_t>::max() : options.exact_witness_max_chars);
    ms[j] = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
  });
  if (progress)
    for (std::size_t j = 0; j < cube.distinct.size(); ++j) {
      const CubeMdp& s = cube.distinct[j];
      *progress << "ttql-certify: Q* of " << s.corners[0].label() << " (" << s.mdp.states << "x" << s.mdp.actions << ", "
                << s.cert.method << (s.cert.method_reason.empty() ? "" : ", " + s.cert.method_reason) << ") certified in "
                << static_cast<long>(ms[j]) << " ms\n";
    }
}

template <class T>
void append(std::vector<Instance>& out, T&& more) {
  for (auto& in : more) out.push_back(std::move(in));
}

}  // namespace

PairResult certify_pair(const MdpPair& pair, const std::string& sha256, const CertifyOptions& options,
                        std::ostream* progress) {
  CornerCube cube = build_corner_cube(pair);
  certify_cube(cube, options, progress);
  release_free_memory();  // the workers' solver memory, before the next phase's peak
  std::vector<SkippedCheck> skipped;  // checks not made, and why (summary.json)
  const auto references = reference_checks(cube, options, skipped, progress);
  release_free_memory();

  PairResult result;
  // qstar: source, target, then the auxiliary MDPs that are neither.
  auto add_qstar = [&](std::size_t j, const char* role) { result.instances.push_back(qstar_instance(cube, j, role, references[j])); };
  add_qstar(cube.source, "source");
  add_qstar(cube.target, "target");
  for (std::size_t j = 0; j < cube.distinct.size(); ++j)
    if (j != cube.source && j != cube.target) add_qstar(j, "auxiliary");

  const SupDistance delta = sup_distance(cube.distinct[cube.source], cube.distinct[cube.target]);
  result.instances.push_back(delta_instance(cube, delta));
  const PairDistances distances = measure_distances(pair);
  append(result.instances, prop1_instances(pair, distances, delta.value));
  append(result.instances, prop1_chain_instances(pair, distances, delta.value));
  append(result.instances, prop1_step_instances(pair, distances, cube));
  // The checker solves the Q* of small MDPs itself, decides what rests on them exactly and
  // rejects an undecided verdict there as weaker (docs/certificate-spec.md, rules 5b, 8c): so
  // where an instance is undecided, those Q* are certified again with exact witnesses.
  if (!options.exact_where_checker_solves) {
    const bool undecided = std::any_of(result.instances.begin(), result.instances.end(),
                                       [](const Instance& in) { return in.verdict == Verdict::undecided; });
    const bool improvable = std::any_of(cube.distinct.begin(), cube.distinct.end(), [](const CubeMdp& s) {
      return !s.cert.exact_witness() && checker_solves_exactly(s.mdp);
    });
    if (undecided && improvable) {
      if (progress) *progress << "ttql-certify: some instance undecided: the small MDPs' Q* again exactly, as the checker solves them\n";
      CertifyOptions exact = options;
      exact.exact_where_checker_solves = true;
      return certify_pair(pair, sha256, exact, progress);
    }
  }
  if (options.rates)
    result.rates = decide_pair_rates(pair, cube.distinct[cube.target], delta.value, options, skipped, progress);

  PairDocuments documents =
      pair_documents(pair, result.instances, result.rates, PairRun{sha256, options.rates, options.rates_n, options.rates_precision, skipped});
  result.certificates = std::move(documents.certificates);
  result.files = std::move(documents.files);
  result.summary = std::move(documents.summary);
  result.warnings = std::move(documents.warnings);
  if (options.coq) {
    std::vector<const RateSeries*> series;
    for (const auto& r : result.rates) series.push_back(&r.series);
    add_pair_coq_scripts(pair, result.certificates, series, result.files, result.coq_notes);
  }
  result.files.emplace_back("summary.json", dump_document(result.summary));  // last
  return result;
}

}  // namespace ttql
