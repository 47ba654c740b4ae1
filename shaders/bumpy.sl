/* bumpy: RISpec 3.2 Appendix A. Displaces the surface along its normal by
 * Km times a texture's value, then recomputes the normal. Without a
 * texture name the surface is left as it is (no lookup is made). */
displacement bumpy(float Km = 1; string texturename = "";)
{
    if (texturename != "") {
        float amp = Km * float texture(texturename, s, t);
        P += amp * normalize(N);
        N = calculatenormal(P);
    }
}
