// placeholder
#include "apps/photomodel/commands.h"
namespace photomodel::cli {
int RunCaptureTest(int, char**) { return 1; }
}  // namespace photomodel::cli
