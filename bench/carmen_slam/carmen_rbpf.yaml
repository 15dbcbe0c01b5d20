matcher: {kernel_size: 2}
