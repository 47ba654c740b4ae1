/* The painted plastic surface (RISpec 3.2 Appendix A): plastic whose
   colour is multiplied by the texture `texturename` at (s, t); with no
   texturename it is plastic. */
surface paintedplastic(float Ka = 1; float Kd = .5; float Ks = .5; float roughness = .1;
                       color specularcolor = 1; string texturename = "";) {
  normal Nf = faceforward(normalize(N), I);
  vector V = -normalize(I);
  color Ct = Cs;
  if (texturename != "") Ct *= color texture(texturename);
  Oi = Os;
  Ci = Os * (Ct * (Ka * ambient() + Kd * diffuse(Nf)) + specularcolor * Ks * specular(Nf, V, roughness));
}
