/* PS1X_API marks the functions and classes of the public headers (<ps1x/ps1x.h>,
 * <ps1x/ps1x_vulkan.h>, <ps1x/ps1x_c.h>). A shared build compiles everything else with hidden
 * visibility, so these declarations are the only symbols its libraries export. In a static
 * build the attribute changes nothing for an executable that links the libraries.
 *
 * Plain C, so that <ps1x/ps1x_c.h> can include it. */
#ifndef PS1X_EXPORT_H_
#define PS1X_EXPORT_H_

#if defined(_WIN32)
#if defined(PS1X_SHARED) && defined(PS1X_BUILDING)
#define PS1X_API __declspec(dllexport)
#elif defined(PS1X_SHARED)
#define PS1X_API __declspec(dllimport)
#else
#define PS1X_API
#endif
#elif defined(__GNUC__) || defined(__clang__)
#define PS1X_API __attribute__((visibility("default")))
#else
#define PS1X_API
#endif

#endif /* PS1X_EXPORT_H_ */
