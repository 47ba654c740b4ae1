/* background: RISpec 3.2 Appendix A. An imager that puts a colour behind
 * the image: where a pixel is not fully covered, the background shows
 * through, and the pixel becomes opaque. */
imager background(color background = 1;)
{
    Ci += (1 - alpha) * background;
    Oi = 1;
    alpha = 1;
}
