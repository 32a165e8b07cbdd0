"""vafts-cosim's Hydra launcher plugin: ``hydra/launcher=ray`` with the app's stop rules (ray_launcher)."""
