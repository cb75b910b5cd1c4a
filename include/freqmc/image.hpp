// SPDX-License-Identifier: MIT
// freqmc/image.hpp — the image error of Durand (2011) §3: pixels × time, lens and light.
//   image/image_setup.hpp     P pixels per axis, the pixel filter, the weights
//   image/filter.hpp          the pixel filter ℓ (box, tent) and its spectrum
//   image/weight.hpp          an integration axis's weight w (uniform, hat) and its spectrum
//   image/scene.hpp           what a scene is to the analysis: its true image and its
//                             weighted spectrum on the support it declares
//   image/moving_texture.hpp  a scene with a finite, sheared spectrum (motion blur)
//   image/moving_box.hpp      edges sheared along time, a light or the lens: motion blur,
//                             soft shadow, defocus, with closed-form pixel references
//   image/scene_algebra.hpp   sums and products of scenes
//   image/textured_box.hpp    an edge times a texture
//   image/moving_rectangle.hpp an edge times an edge across the other image axis
//   image/image_pattern.hpp   a per-pixel sampler's draws over the image as one pattern
//   image/render.hpp          the estimated, true and error images (eqs. 21, 22)
//   image/image_spectrum.hpp  an image's spectrum across pixels (its FFT, in freqmc/fft.hpp:
//                             image/fast_image_spectrum.hpp)
//   image/error_analysis.hpp  what an error image's spectrum says: radial power,
//                             anisotropy, low-frequency energy, neighbour correlation
//   image/float_image.hpp     float images (PFM) from and to files
//   image/support_spectrum.hpp the pattern's spectrum on a scene's support, as one GEMM
//   image/prediction.hpp      the error image's spectrum from Ŝ and f̂ (eq. 23), Parseval,
//                             and its expectation over a random shift
//   image/image_sweep.hpp     pixels × time sweeps through the sweep runner, and their rates
//   image/pixel_variance.hpp  one pixel's expected squared error on a scene's support, where
//                             the frequency cube cannot be held (5-D)
#pragma once

#include "freqmc/freqmc.hpp"

#include "freqmc/image/error_analysis.hpp"
#include "freqmc/image/filter.hpp"
#include "freqmc/image/float_image.hpp"
#include "freqmc/image/image_pattern.hpp"
#include "freqmc/image/image_setup.hpp"
#include "freqmc/image/image_spectrum.hpp"
#include "freqmc/image/image_sweep.hpp"
#include "freqmc/image/moving_box.hpp"
#include "freqmc/image/moving_rectangle.hpp"
#include "freqmc/image/moving_texture.hpp"
#include "freqmc/image/pixel_variance.hpp"
#include "freqmc/image/prediction.hpp"
#include "freqmc/image/render.hpp"
#include "freqmc/image/scene.hpp"
#include "freqmc/image/scene_algebra.hpp"
#include "freqmc/image/support_spectrum.hpp"
#include "freqmc/image/textured_box.hpp"
#include "freqmc/image/weight.hpp"
