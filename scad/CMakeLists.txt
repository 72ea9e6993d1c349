# The native .scad front end: OpenSCAD 2021.01's language -> the .csg flat tree (parser/'s Ast).
# A stage after geometry: it uses geometry's OpenSCAD-exact degree trigonometry and DXF reading
# (dxf_dim(), dxf_cross()); nothing in the engine uses it.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
csgeval_stage(scad
  SOURCES
    arguments.cpp
    builtin_extrusions.cpp
    builtin_files.cpp
    builtin_functions_dxf.cpp
    builtin_functions_list.cpp
    builtin_functions_math.cpp
    builtin_functions_search.cpp
    builtin_operations.cpp
    builtin_primitives.cpp
    builtin_registry.cpp
    builtin_transforms.cpp
    call_function.cpp
    color_names.cpp
    comprehension.cpp
    context.cpp
    control_modules.cpp
    customizer.cpp
    echo_format.cpp
    evaluate_expression.cpp
    evaluate_file.cpp
    expression_text.cpp
    file_reference.cpp
    instantiate.cpp
    interpreter_context.cpp
    lexer.cpp
    library_paths.cpp
    messages.cpp
    node_builder.cpp
    number_format.cpp
    parse_expression.cpp
    parse_statement.cpp
    result_tree.cpp
    session.cpp
    source_files.cpp
    utf8.cpp
    value.cpp
    value_multiply.cpp
    value_operators.cpp
    write_csg.cpp
  DEPENDS parser geometry
  PRIVATE Eigen3::Eigen PkgConfig::PC_HARFBUZZ Boost::headers)
