/* Lumps from three octaves of noise of where the point is in shader space,
 * along the normal, within [-amp, amp]. */
displacement lumpy(float amp = 0.1, freq = 3;)
{
    point Q = transform("shader", P) * freq;
    float n = 0.5 * noise(Q) + 0.3 * noise(2.03 * Q) + 0.2 * noise(4.1 * Q);
    P += amp * (2 * n - 1) * normalize(N);
    N = calculatenormal(P);
}
