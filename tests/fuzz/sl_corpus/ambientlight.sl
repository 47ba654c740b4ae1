/* The ambient light (RISpec 3.2 Appendix A). */
light ambientlight(float intensity = 1; color lightcolor = 1;) {
  Cl = intensity * lightcolor;
}
