// Placeholder: written with the tree stage.
#include "tree/tree_builder.h"
