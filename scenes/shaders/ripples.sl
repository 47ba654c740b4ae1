/* Concentric ripples that fade with distance from a centre (in shader
 * space), along the normal. The amplitude never exceeds amp. */
displacement ripples(float amp = 0.1, wavelength = 0.6, decay = 0.3;
                     point centre = point "shader" (0, 0, 0);)
{
    point Q = transform("shader", P);
    float r = distance(Q, centre);
    float h = amp * cos(2 * PI * r / wavelength) * exp(-decay * r);
    P += h * normalize(N);
    N = calculatenormal(P);
}
