// A deliberate upward include, used only by the test Layering.CatchesAnUpwardInclude: checked
// as if it were a core file, it must make the layering check fail.
#include "rbso/engine/mission.hpp"
