//! Metrics: Chamfer distance, PSNR/SSIM, albedo scale alignment and env-map error.
