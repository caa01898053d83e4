//! Image comparison: FLIP, RMSE and PSNR, heat-maps, and the like-with-like cross-check protocol.
