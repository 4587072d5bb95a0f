// placeholder
#include "apps/photomodel/commands.h"
namespace photomodel::cli {
int RunArm(int, char**) { return 1; }
}  // namespace photomodel::cli
