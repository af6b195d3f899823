// The distributed engine's registration point and the launcher's rank (campaign_run.hpp).
#include <cstdlib>
#include <string>

#include "ttql/campaign/campaign_run.hpp"

namespace ttql {
namespace {
const CampaignEngine* registered = nullptr;
}  // namespace

void register_campaign_engine(const CampaignEngine* engine) { registered = engine; }
const CampaignEngine* campaign_engine() { return registered; }

namespace {
int rank_from(std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (const char* v = std::getenv(name); v && *v && std::string(v).size() < 10 &&
                                           std::string(v).find_first_not_of("0123456789") == std::string::npos)
      return std::atoi(v);
  return -1;
}
}  // namespace

int launcher_rank() { return rank_from({"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}); }

int slurm_task_rank() { return rank_from({"SLURM_PROCID"}); }

}  // namespace ttql
