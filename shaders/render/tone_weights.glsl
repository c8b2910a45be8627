// Praun et al.'s per-vertex tone (ToneEvaluation::PerVertex): the vertex shader turns its
// lookup value into blend weights over white and the TAM's tones, and the rasteriser
// interpolates the weights, so one face blends the tones of all three of its vertices (up to
// six: Praun's 6-way blend). Weight j belongs to white (j = 0) or tone j - 1.
#define TONE_WEIGHT_VECS 8 // 32 weights: white and up to 31 tones
#define MAX_WEIGHTED_TONES (TONE_WEIGHT_VECS * 4 - 1)
