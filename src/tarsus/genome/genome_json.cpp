// Placeholder until the JSON reader lands (owned by the genome helper).
#include "tarsus/genome/genome_json.hpp"
