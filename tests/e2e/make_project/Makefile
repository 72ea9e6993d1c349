# A small OpenSCAD project as users write them: run it with the real openscad, or with
# PATH=DIR:$PATH where DIR/openscad links to tools/openscad-csgeval.
OPENSCAD ?= openscad

.PHONY: all
all: small.stl big.off outline.dxf

small.stl: model.scad
	$(OPENSCAD) -o $@ -d $@.deps -m make -D 'w=12' -D 'label="B"' model.scad

big.off: model.scad params.json
	$(OPENSCAD) -o $@ -d $@.deps -m make -p params.json -P big model.scad

outline.dxf: model.scad
	$(OPENSCAD) -o $@ -d $@.deps --render -D 'w=7' -D flat=true model.scad

# -m make asks for imported files by their absolute names.
%.stl: %.scad
	$(OPENSCAD) -o $@ $<

-include *.deps
