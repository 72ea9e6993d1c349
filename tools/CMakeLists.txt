# The csgeval CLI lands with the parser.
