# A model's whole evaluation: compile, the engine for the top level and every nested boolean,
# operands OpenSCAD drops, the self-union repair of the result.
csgeval_stage(model SOURCES evaluate_model.cpp DEPENDS io)
