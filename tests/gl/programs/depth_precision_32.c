/* Depth precision with a 32-bit depth buffer: planes crossing far away and small quads just in
 * front of walls at growing distances (harness_depth_precision_scene). */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 72, .depth_bits = 32};

void draw(void) { harness_depth_precision_scene(); }
