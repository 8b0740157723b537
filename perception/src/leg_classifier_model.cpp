// The leg classifier as fitted by leg_train on Leigh et al.'s leg training data (BSD-3,
// ../shared/data/leg_training/): positive_1..4 and the left and right people-free scans,
// each segment also with only every k-th of its points, k = 2 .. 3 (as seen from farther).
// Held out (positive_6, positive_7, rear scans): precision 0.183, recall 0.940;
// with their thinned copies: precision 0.235, recall 0.894.
// Regenerate: build/host-release/firmware/leg_train --out perception/src/leg_classifier_model.cpp
#include "socnav/perception/leg_classifier.hpp"

namespace socnav::perception {

const LegClassifierModel& trained_leg_classifier() {
  static const LegClassifierModel model = [] {
    LegClassifierModel m;
    // feature, threshold, polarity, alpha
    const Stump stumps[] = {
        {2, 6.050260e-02f, -1.0f, 4.929865e-01f},   {3, 1.229220e-02f, 1.0f, 3.158369e-01f},
        {5, 1.434618e-01f, -1.0f, 2.725895e-01f},   {9, 2.998500e+00f, 1.0f, 2.251307e-01f},
        {0, 2.524928e+00f, 1.0f, 2.572128e-01f},    {10, 2.999500e+00f, 1.0f, 1.943989e-01f},
        {7, 5.480930e-03f, -1.0f, 1.809493e-01f},   {0, 3.881511e+00f, 1.0f, 1.322628e-01f},
        {2, 7.733840e-02f, -1.0f, 1.706649e-01f},   {3, 1.689270e-02f, 1.0f, 1.347392e-01f},
        {5, 2.197044e-01f, -1.0f, 1.034992e-01f},   {10, 2.695001e-01f, -1.0f, 1.215421e-01f},
        {8, 5.045644e-01f, -1.0f, 9.802474e-02f},   {7, 6.984919e-09f, -1.0f, 8.873440e-02f},
        {1, 2.306320e-01f, -1.0f, 1.139651e-01f},   {3, 6.959490e-03f, 1.0f, 1.084066e-01f},
        {7, 2.477425e-03f, -1.0f, 9.379191e-02f},   {10, 2.999500e+00f, 1.0f, 8.592082e-02f},
        {10, -1.950001e-01f, -1.0f, 9.623582e-02f}, {0, 1.497866e+00f, 1.0f, 8.512077e-02f},
        {2, 5.118207e-02f, -1.0f, 8.621126e-02f},   {3, 6.318086e-03f, 1.0f, 9.255625e-02f},
        {7, 8.777183e-09f, -1.0f, 7.569219e-02f},   {5, 5.814413e-02f, 1.0f, 1.203520e-01f},
        {2, 3.632067e-02f, -1.0f, 9.048637e-02f},   {1, 9.587879e-02f, 1.0f, 6.352875e-02f},
        {4, 2.619068e-16f, -1.0f, 7.078738e-02f},   {6, 2.515076e-01f, -1.0f, 7.067531e-02f},
        {0, 3.349750e+00f, 1.0f, 6.675033e-02f},    {9, 2.998500e+00f, 1.0f, 7.263033e-02f},
        {9, 3.604999e-01f, -1.0f, 7.777357e-02f},   {5, 5.204474e-02f, 1.0f, 7.833456e-02f},
        {0, 1.868835e+00f, 1.0f, 5.718609e-02f},    {2, 5.118915e-02f, -1.0f, 5.811378e-02f},
        {3, 9.560043e-03f, 1.0f, 5.894149e-02f},    {7, 7.998431e-03f, -1.0f, 6.517087e-02f},
        {3, 2.196737e-02f, 1.0f, 6.268239e-02f},    {9, 2.998500e+00f, 1.0f, 6.193970e-02f},
        {9, 3.604999e-01f, -1.0f, 6.811022e-02f},   {5, 3.279079e-01f, -1.0f, 6.834479e-02f},
        {0, 4.034202e+00f, 1.0f, 5.243477e-02f},    {6, 2.799077e-01f, -1.0f, 6.173347e-02f},
        {2, 6.079833e-02f, 1.0f, 5.990258e-02f},    {9, 2.998500e+00f, 1.0f, 5.443303e-02f},
        {9, 3.604999e-01f, -1.0f, 5.955671e-02f},   {1, 1.687488e-01f, -1.0f, 5.608410e-02f},
        {5, 9.853311e-02f, 1.0f, 4.757002e-02f},    {3, 3.991060e-03f, 1.0f, 4.606174e-02f},
        {2, 3.496543e-02f, -1.0f, 6.314354e-02f},   {1, 8.410591e-02f, 1.0f, 4.904285e-02f},
        {4, 5.249980e-02f, 1.0f, 6.123039e-02f},    {9, 2.998500e+00f, 1.0f, 6.110450e-02f},
        {9, 3.604999e-01f, -1.0f, 4.961652e-02f},   {9, -2.565000e-01f, 1.0f, 5.751869e-02f},
        {10, 3.260001e-01f, -1.0f, 5.388605e-02f},  {10, 2.876000e+00f, 1.0f, 7.327267e-02f},
        {10, 4.140000e-01f, -1.0f, 6.695122e-02f},  {10, 2.876000e+00f, 1.0f, 6.064817e-02f},
        {10, 4.140000e-01f, -1.0f, 5.514389e-02f},  {10, 2.876000e+00f, 1.0f, 5.029390e-02f},
    };
    for (const Stump& s : stumps) m.stumps[m.count++] = s;
    return m;
  }();
  return model;
}

}  // namespace socnav::perception
