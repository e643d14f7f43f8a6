propeller: {blade_count: 4.5}
