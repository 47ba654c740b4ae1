/* null: RISpec 3.2 Appendix A. Does nothing: a surface with it sets no
 * colour of its own (Ci stays black and Oi is Os). Displacement "null",
 * Atmosphere "null" and Imager "null" bind no shader at all. */
surface null()
{
}
