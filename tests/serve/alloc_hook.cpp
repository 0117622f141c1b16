// This binary's counting operator new (see the header).
#include "../support/counting_new.hpp"
