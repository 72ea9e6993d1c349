// dxf_dim() and dxf_cross() read DXF dimensions and crossings.
echo(dxf_dim(file = "lib/example009.dxf", name = "bodywidth"));
echo(dxf_dim(file = "lib/example009.dxf", name = "fanrot"));
echo(dxf_dim(file = "lib/example009.dxf", name = "nosuch"));
echo(dxf_cross(file = "lib/example009.dxf", layer = "fan_side_center"));
echo(dxf_dim(file = "lib/missing.dxf", name = "x"), dxf_dim(file = "lib/example009.dxf", name = "bodywidth", what = 1));
