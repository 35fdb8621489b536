// Placeholder: written with the motion stage.
#include "cli/motion_input.h"
