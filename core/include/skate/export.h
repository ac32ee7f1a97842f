#pragma once
// Symbols of skate::core that plugins (built with hidden visibility) link against.
#define SKATE_API __attribute__((visibility("default")))
