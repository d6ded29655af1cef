// Internal: which sanitizer, if any, this translation unit is built with
// (g++ defines __SANITIZE_*__, clang answers __has_feature).
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define GOLEM_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GOLEM_ASAN 1
#endif
#endif

#if defined(__SANITIZE_THREAD__)
#define GOLEM_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define GOLEM_TSAN 1
#endif
#endif
