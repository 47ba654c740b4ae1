/* The shiny metal surface (RISpec 3.2 Appendix A): metal plus the
   environment map `texturename` in the reflected direction (world space);
   with no texturename it is metal. */
surface shinymetal(float Ka = 1; float Ks = 1; float Kr = 1; float roughness = .1; string texturename = "";) {
  normal Nf = faceforward(normalize(N), I);
  vector V = -normalize(I);
  Oi = Os;
  Ci = Os * Cs * (Ka * ambient() + Ks * specular(Nf, V, roughness));
  if (texturename != "") {
    vector D = reflect(I, Nf);
    D = vtransform("world", D);
    Ci += Os * Cs * Kr * color environment(texturename, D);
  }
}
