#include "app/job_farm.h"

namespace fleetplay {
namespace {
JobFarm* g_farm = nullptr;
}

JobFarm* job_farm() { return g_farm; }
void set_job_farm(JobFarm* farm) { g_farm = farm; }

}  // namespace fleetplay
