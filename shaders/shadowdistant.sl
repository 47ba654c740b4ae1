/* The distant light with a shadow map (Advanced RenderMan 14.2):
   distantlight, darkened by shadow() of the map `shadowname` (none: no
   shadow). The map is usually rendered with an orthographic camera looking
   along the light. */
light shadowdistant(float intensity = 1; color lightcolor = 1;
                    point from = point "shader" (0, 0, 0); point to = point "shader" (0, 0, 1);
                    string shadowname = ""; float samples = 16; float blur = 0; float width = 1;
                    float bias = 0;) {
  solar(to - from, 0.0) {
    Cl = intensity * lightcolor;
    if (shadowname != "")
      Cl *= 1 - shadow(shadowname, Ps, "samples", samples, "blur", blur, "width", width, "bias", bias);
  }
}
