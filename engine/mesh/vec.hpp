// Mesh vertices are the kernel's plain double vectors.
#pragma once

#include "kernel/vec.hpp"
