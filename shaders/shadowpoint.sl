/* The point light with six shadow maps (Advanced RenderMan 14.2):
   pointlight, darkened by the map of the cube face the light's ray leaves
   through: sfpx for rays along +x (world space), sfnx along -x, and so on.
   Each map is a 90-degree view from the light along its axis; a face with
   no map casts no shadow. */
light shadowpoint(float intensity = 1; color lightcolor = 1; point from = point "shader" (0, 0, 0);
                  string sfpx = ""; string sfnx = ""; string sfpy = ""; string sfny = "";
                  string sfpz = ""; string sfnz = "";
                  float samples = 16; float blur = 0; float width = 1; float bias = 0;) {
  illuminate(from) {
    Cl = intensity * lightcolor / (L . L);
    vector Lw = vtransform("world", L);
    float x = xcomp(Lw), y = ycomp(Lw), z = zcomp(Lw);
    float ax = abs(x), ay = abs(y), az = abs(z);
    float inshadow = 0;
    if (ax >= ay && ax >= az) {
      if (x > 0) {
        if (sfpx != "") inshadow = shadow(sfpx, Ps, "samples", samples, "blur", blur, "width", width, "bias", bias);
      } else {
        if (sfnx != "") inshadow = shadow(sfnx, Ps, "samples", samples, "blur", blur, "width", width, "bias", bias);
      }
    } else if (ay >= az) {
      if (y > 0) {
        if (sfpy != "") inshadow = shadow(sfpy, Ps, "samples", samples, "blur", blur, "width", width, "bias", bias);
      } else {
        if (sfny != "") inshadow = shadow(sfny, Ps, "samples", samples, "blur", blur, "width", width, "bias", bias);
      }
    } else {
      if (z > 0) {
        if (sfpz != "") inshadow = shadow(sfpz, Ps, "samples", samples, "blur", blur, "width", width, "bias", bias);
      } else {
        if (sfnz != "") inshadow = shadow(sfnz, Ps, "samples", samples, "blur", blur, "width", width, "bias", bias);
      }
    }
    Cl *= 1 - inshadow;
  }
}
