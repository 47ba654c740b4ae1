/* The constant surface (RISpec 3.2 Appendix A). */
surface constant() {
  Oi = Os;
  Ci = Os * Cs;
}
