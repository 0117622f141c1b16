// This binary's counting allocator (see the header).
#include "../support/counting_new.hpp"
