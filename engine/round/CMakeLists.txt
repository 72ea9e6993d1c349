# Rounding to doubles, and the boolean engine's entry (engine/evaluate.hpp: arrangement, extraction,
# rounding), the valid-solid check and the self-union repair that build on it.
csgeval_stage(round
  SOURCES round.cpp self_intersections.cpp valid_solid.cpp self_union.cpp ../evaluate.cpp
  HEADERS ../evaluate.hpp
  DEPENDS extract)
