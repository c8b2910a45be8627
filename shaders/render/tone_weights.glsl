// Praun et al.'s per-vertex tone (ToneEvaluation::PerVertex): the vertex shader turns its
// lookup value into the Appendix B blend of one TAM layer (layer k holds white or tone k - 1 in
// r and tone k in g): weight 1 - w on its r and w on its g. The rasteriser interpolates the
// weights of every layer, so one face blends the tones of all three of its vertices (up to six
// tones in up to three layers: Praun's 6-way blend).
#define TONE_WEIGHT_VECS 4 // layers 0..15: up to 16 tones
#define MAX_WEIGHTED_TONES (TONE_WEIGHT_VECS * 4)
