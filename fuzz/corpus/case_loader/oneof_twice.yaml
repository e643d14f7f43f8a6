environment: {calm: {}, regular: {height_m: 1}}
