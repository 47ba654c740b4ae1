/* depthcue: RISpec 3.2 Appendix A. Fades the surface colour into the
 * background colour linearly with depth (0 at the near clipping plane, 1
 * at the far one), from mindistance to maxdistance; past maxdistance
 * only the background is left, fully opaque. */
volume depthcue(float mindistance = 0, maxdistance = 1; color background = 0;)
{
    float d = clamp((depth(P) - mindistance) / (maxdistance - mindistance), 0, 1);
    Ci = mix(Ci, background, d);
    Oi = mix(Oi, color(1, 1, 1), d);
}
