tarsus_add_module(genome
  SOURCES bezier.cpp genome.cpp genome_json.cpp
  DEPS tarsus::core nlohmann_json::nlohmann_json)
