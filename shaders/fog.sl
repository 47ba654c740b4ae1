/* fog: RISpec 3.2 Appendix A. Light is absorbed exponentially along the
 * ray from the eye: a fraction exp(-length(I) / distance) of the surface
 * colour reaches the eye and the rest is the fog's colour. */
volume fog(float distance = 1; color background = 0;)
{
    float d = 1 - exp(-length(I) / distance);
    Ci = mix(Ci, background, d);
    Oi = mix(Oi, color(1, 1, 1), d);
}
