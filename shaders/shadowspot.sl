/* The spot light with a shadow map (Advanced RenderMan 14.2): spotlight,
   darkened by shadow() of the map `shadowname` (none: no shadow). */
light shadowspot(float intensity = 1; color lightcolor = 1;
                 point from = point "shader" (0, 0, 0); point to = point "shader" (0, 0, 1);
                 float coneangle = radians(30); float conedeltaangle = radians(5);
                 float beamdistribution = 2; string shadowname = "";
                 float samples = 16; float blur = 0; float width = 1; float bias = 0;) {
  uniform vector A = normalize(to - from);
  illuminate(from, A, coneangle) {
    float cosangle = (L . A) / length(L);
    float atten = pow(cosangle, beamdistribution) / (L . L);
    atten *= smoothstep(cos(coneangle), cos(coneangle - conedeltaangle), cosangle);
    if (shadowname != "")
      atten *= 1 - shadow(shadowname, Ps, "samples", samples, "blur", blur, "width", width, "bias", bias);
    Cl = atten * intensity * lightcolor;
  }
}
